// The HLSL entry point for glslang's C interface, which names none before
// glslang 13 (glslang_shader_set_entry_point): its shader handle holds the
// C++ TShader first (glslang_c_interface.cpp), and TShader::setEntryPoint
// is the public C++ call glslang 13's C function makes.
#include <glslang/Include/glslang_c_interface.h>
#include <glslang/Public/ShaderLang.h>

struct glslang_shader_s {
    glslang::TShader *shader;
};

extern "C" void glint__glslang_set_entry_point(glslang_shader_t *shader, const char *name)
{
    shader->shader->setEntryPoint(name);
}
