/* Counting a SPIR-V module's instructions (the SPIR-V specification's
 * physical layout: a five-word header, then instructions whose first
 * word is the word count << 16 | the opcode). */
#include <string.h>

#include "spirv.h"

enum {
    SPV_MAGIC = 0x07230203,
    OP_EXT_INST_IMPORT = 11,
    OP_EXT_INST = 12,
    OP_FUNCTION = 54,
    OP_FUNCTION_PARAMETER = 55,
    OP_FUNCTION_END = 56,
    OP_LABEL = 248
};

const char *glint__spirv_ext_name(int k)
{
    /* GLSL.std.450, by number (the extended instruction set's specification) */
    static const char *const names[GLINT__SPIRV_EXT_MAX] = {
        [1] = "Round",       [2] = "RoundEven",  [3] = "Trunc",       [4] = "FAbs",
        [5] = "SAbs",        [6] = "FSign",      [7] = "SSign",       [8] = "Floor",
        [9] = "Ceil",        [10] = "Fract",     [11] = "Radians",    [12] = "Degrees",
        [13] = "Sin",        [14] = "Cos",       [15] = "Tan",        [16] = "Asin",
        [17] = "Acos",       [18] = "Atan",      [19] = "Sinh",       [20] = "Cosh",
        [21] = "Tanh",       [22] = "Asinh",     [23] = "Acosh",      [24] = "Atanh",
        [25] = "Atan2",      [26] = "Pow",       [27] = "Exp",        [28] = "Log",
        [29] = "Exp2",       [30] = "Log2",      [31] = "Sqrt",       [32] = "InverseSqrt",
        [37] = "FMin",       [38] = "UMin",      [39] = "SMin",       [40] = "FMax",
        [41] = "UMax",       [42] = "SMax",      [43] = "FClamp",     [44] = "UClamp",
        [45] = "SClamp",     [46] = "FMix",      [48] = "Step",       [49] = "SmoothStep",
        [50] = "Fma",        [53] = "Ldexp",     [66] = "Length",     [67] = "Distance",
        [68] = "Cross",      [69] = "Normalize", [70] = "FaceForward", [71] = "Reflect",
        [72] = "Refract",    [79] = "NMin",      [80] = "NMax",       [81] = "NClamp"};
    return k > 0 && k < GLINT__SPIRV_EXT_MAX ? names[k] : NULL;
}

int glint__spirv_count(const uint32_t *code, size_t words, glint__spirv_counts *out)
{
    memset(out, 0, sizeof *out);
    if (!code || words < 5 || code[0] != SPV_MAGIC)
        return -1;
    uint32_t glsl_set = 0; /* the result id of the GLSL.std.450 import */
    int in_function = 0;
    for (size_t i = 5; i < words;) {
        uint32_t count = code[i] >> 16, op = code[i] & 0xffffu;
        if (count == 0 || i + count > words)
            return -1;
        if (op == OP_EXT_INST_IMPORT && count >= 3 &&
            strncmp((const char *)&code[i + 2], "GLSL.std.450", (count - 2) * 4) == 0)
            glsl_set = code[i + 1];
        else if (op == OP_FUNCTION)
            in_function = 1;
        else if (op == OP_FUNCTION_END)
            in_function = 0;
        else if (in_function && op != OP_LABEL && op != OP_FUNCTION_PARAMETER) {
            out->instructions++;
            /* OpExtInst: type, result, set, instruction, operands */
            if (op == OP_EXT_INST && count >= 5 && code[i + 3] == glsl_set) {
                out->ext_calls++;
                if (code[i + 4] < GLINT__SPIRV_EXT_MAX)
                    out->ext[code[i + 4]]++;
            }
        }
        i += count;
    }
    return 0;
}
