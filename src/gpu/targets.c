/* The AMD families glint compiles for, and how a user names them. */
#include <stdio.h>
#include <string.h>
#include <strings.h>

#include "gpu.h"

/* Mesa's family names (RADV_FORCE_FAMILY takes them, lower case), as
 * Mesa 22.3 spells them; RDNA 3's are navi31..33 in later versions, tried
 * when the first name is not known. Only families this table lists reach
 * the driver: RADV aborts on a name it does not know. The first five are
 * the defaults, one per generation. */
static const glint_gpu_target targets[] = {
    {"polaris10", "GCN 4", "gcn4", "gfx803", NULL},
    {"vega10", "GCN 5", "gcn5", "gfx900", NULL},
    {"navi10", "RDNA 1", "rdna1", "gfx1010", NULL},
    {"navi21", "RDNA 2", "rdna2", "gfx1030", NULL},
    {"gfx1100", "RDNA 3", "rdna3", "gfx1100", "navi31"},
    {"polaris11", "GCN 4", NULL, "gfx803", NULL},
    {"polaris12", "GCN 4", NULL, "gfx803", NULL},
    {"vega12", "GCN 5", NULL, "gfx904", NULL},
    {"vega20", "GCN 5", NULL, "gfx906", NULL},
    {"raven", "GCN 5", NULL, "gfx902", NULL},
    {"navi12", "RDNA 1", NULL, "gfx1011", NULL},
    {"navi14", "RDNA 1", NULL, "gfx1012", NULL},
    {"navi22", "RDNA 2", NULL, "gfx1031", NULL},
    {"navi23", "RDNA 2", NULL, "gfx1032", NULL},
    {"navi24", "RDNA 2", NULL, "gfx1034", NULL},
    {"gfx1101", "RDNA 3", NULL, "gfx1101", "navi32"},
    {"gfx1102", "RDNA 3", NULL, "gfx1102", "navi33"},
};

enum { DEFAULTS = 5 };

size_t glint_gpu_target_count(void)
{
    return sizeof targets / sizeof targets[0];
}

size_t glint_gpu_default_target_count(void)
{
    return DEFAULTS;
}

const glint_gpu_target *glint_gpu_target_at(size_t i)
{
    return i < glint_gpu_target_count() ? &targets[i] : NULL;
}

int glint_gpu_target_find(const char *name)
{
    if (!name || !*name)
        return -1;
    for (size_t i = 0; i < glint_gpu_target_count(); i++)
        if (strcasecmp(name, targets[i].name) == 0 ||
            (targets[i].alias && strcasecmp(name, targets[i].alias) == 0) ||
            (targets[i].also && strcasecmp(name, targets[i].also) == 0))
            return (int)i;
    /* an ISA name: the first family with it */
    for (size_t i = 0; i < glint_gpu_target_count(); i++)
        if (strcasecmp(name, targets[i].isa) == 0)
            return (int)i;
    return -1;
}

void glint_gpu_target_names(char *buf, size_t size)
{
    size_t w = 0;
    if (!size)
        return;
    buf[0] = '\0';
    for (size_t i = 0; i < glint_gpu_target_count() && w < size; i++) {
        int k = snprintf(buf + w, size - w, "%s%s%s%s%s", i ? ", " : "", targets[i].name,
                         targets[i].alias ? " (" : "", targets[i].alias ? targets[i].alias : "",
                         targets[i].alias ? ")" : "");
        if (k < 0)
            break;
        w += (size_t)k;
    }
}
