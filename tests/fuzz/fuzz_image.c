/* libFuzzer target for the image readers (glint_image_decode: PNG through
 * libspng, PFM by hand): any bytes are a file, decoded as 8-bit sRGB and
 * as linear floats. It must never crash, leak or allocate past the limits;
 * both decodings must agree on the outcome and the size; an error must
 * name the file and leave no pixels; a PNG's floats must lie in [0, 1], a
 * PFM's must be finite and give the 8-bit pixels glint_image_encode_srgb
 * does. Run (README, "Fuzzing"):
 *   make fuzz      or   build-fuzz/fuzz_image -max_total_time=60 CORPUS tests/fuzz/corpus_image */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "image.h"

#define NAME "fuzz-input"

static void check(int ok, const char *what)
{
    if (!ok) {
        fprintf(stderr, "fuzz_image: %s\n", what);
        abort();
    }
}

int LLVMFuzzerInitialize(int *argc, char ***argv);
int LLVMFuzzerInitialize(int *argc, char ***argv)
{
    (void)argc;
    (void)argv;
    return 0;
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);
int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    glint_image a, b;
    glint_error ea, eb;
    memset(&ea, 0, sizeof ea);
    memset(&eb, 0, sizeof eb);
    glint_result ra = glint_image_decode(NAME, data, size, GLINT_PIXELS_SRGB8, &a, &ea);
    glint_result rb = glint_image_decode(NAME, data, size, GLINT_PIXELS_LINEAR, &b, &eb);
    check((ra == GLINT_OK) == (rb == GLINT_OK), "the two decodings disagree on the outcome");
    if (ra != GLINT_OK) {
        check(a.rgb8 == NULL && a.rgb == NULL && b.rgb8 == NULL && b.rgb == NULL,
              "pixels left on failure");
        check(strstr(ea.message, "'" NAME "'") != NULL && strstr(eb.message, "'" NAME "'") != NULL,
              "a message that does not name the file");
        return 0;
    }
    check(a.width == b.width && a.height == b.height && a.format == b.format,
          "the two decodings disagree on the size");
    check(a.width >= 1 && a.height >= 1 && a.width <= GLINT_IMAGE_MAX_SIDE &&
              a.height <= GLINT_IMAGE_MAX_SIDE &&
              (uint64_t)a.width * (uint64_t)a.height <= GLINT_IMAGE_MAX_PIXELS,
          "a size past the limits");
    check(a.rgb8 && !a.rgb && b.rgb && !b.rgb8, "the pixels not of the type asked for");
    size_t n = 3 * (size_t)a.width * (size_t)a.height;
    for (size_t i = 0; i < n; i++) {
        check(isfinite(b.rgb[i]), "a value that is not finite");
        if (a.format == GLINT_IMAGE_FORMAT_PNG)
            check(b.rgb[i] >= 0.0f && b.rgb[i] <= 1.0f, "a PNG's value outside [0, 1]");
    }
    if (a.format == GLINT_IMAGE_FORMAT_PFM) {
        uint8_t *want = malloc(n);
        check(want != NULL, "out of memory");
        glint_image_encode_srgb(b.rgb, a.width, a.height, want);
        check(memcmp(want, a.rgb8, n) == 0, "a PFM's bytes that are not its floats encoded");
        free(want);
    }
    glint_image_free(&a);
    glint_image_free(&b);
    return 0;
}
