/* RADV's null device: Vulkan pipelines compiled for an AMD family that is
 * not present, one child process per family (radv.h). */
#include <dirent.h>
#include <errno.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/utsname.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include <vulkan/vulkan.h>

#include "../common/error.h"
#include "../common/fd.h"
#include "child.h"
#include "radv.h"

/* ---- where the driver is ---- */

/* The loader's search path for driver files (its documentation:
 * XDG_CONFIG_DIRS, SYSCONFDIR, XDG_DATA_HOME, XDG_DATA_DIRS), each with
 * vulkan/icd.d. */
static int find_in(const char *dir, const char *prefix, const char *machine, char *path,
                   size_t size)
{
    char d[4096];
    snprintf(d, sizeof d, "%s/vulkan/icd.d", dir);
    DIR *h = opendir(d);
    if (!h)
        return -1;
    int found = -1;
    char any[4096] = "";
    for (struct dirent *e; (e = readdir(h));) {
        if (strncmp(e->d_name, prefix, strlen(prefix)) != 0 || !strstr(e->d_name, ".json"))
            continue;
        if (strstr(e->d_name, machine)) {
            snprintf(path, size, "%s/%s", d, e->d_name);
            found = 0;
            break;
        }
        if (!any[0] && snprintf(any, sizeof any, "%s/%s", d, e->d_name) >= (int)sizeof any)
            any[0] = '\0'; /* a path too long to use */
    }
    closedir(h);
    if (found != 0 && any[0]) {
        snprintf(path, size, "%s", any);
        found = 0;
    }
    return found;
}

/* GLINT_VULKAN_DRIVER, when set, names the driver file and nothing is
 * searched: empty, or a file that cannot be read, is no driver. */
static int named_driver(const char *named, const char *env, const char *label, char *path,
                        size_t size)
{
    if (!*named) {
        snprintf(path, size, "no %s driver: %s is set and empty", label, env);
        return -1;
    }
    if (access(named, R_OK) != 0) {
        snprintf(path, size, "no %s driver: %s names '%s': %s", label, env, named,
                 strerror(errno));
        return -1;
    }
    if (snprintf(path, size, "%s", named) >= (int)size) {
        snprintf(path, size, "no %s driver: %s is too long a path", label, env);
        return -1;
    }
    return 0;
}

int glint__radv_driver_file(char *path, size_t size)
{
    return glint__vulkan_driver_file("radeon_icd", "GLINT_VULKAN_DRIVER", "RADV", path, size);
}

int glint__vulkan_driver_file(const char *prefix, const char *env, const char *label,
                              char *path, size_t size)
{
    const char *named = getenv(env);
    if (named)
        return named_driver(named, env, label, path, size);
    struct utsname u;
    const char *machine = uname(&u) == 0 ? u.machine : "x86_64";
    const char *fixed[] = {"/etc/xdg", "/etc", "/usr/local/share", "/usr/share"};
    const char *lists[] = {getenv("XDG_CONFIG_DIRS"), getenv("XDG_DATA_DIRS")};
    for (size_t l = 0; l < 2; l++) {
        if (!lists[l] || !*lists[l])
            continue;
        char copy[4096];
        snprintf(copy, sizeof copy, "%s", lists[l]);
        for (char *save = NULL, *dir = strtok_r(copy, ":", &save); dir;
             dir = strtok_r(NULL, ":", &save))
            if (find_in(dir, prefix, machine, path, size) == 0)
                return 0;
    }
    for (size_t i = 0; i < sizeof fixed / sizeof fixed[0]; i++)
        if (find_in(fixed[i], prefix, machine, path, size) == 0)
            return 0;
    snprintf(path, size,
             "no %s driver file (%s.*.json) in vulkan/icd.d under /etc, "
             "/usr/local/share, /usr/share or XDG_DATA_DIRS (Debian: mesa-vulkan-drivers)",
             label, prefix);
    return -1;
}

/* ---- in the child ---- */

typedef struct child {
    VkInstance instance;
    VkDevice device;
    VkDescriptorSetLayout compute_set, graphics_set;
    VkPipelineLayout compute_layout, graphics_layout;
    VkRenderPass pass;
    PFN_vkGetPipelineExecutablePropertiesKHR get_executables;
    PFN_vkGetPipelineExecutableStatisticsKHR get_statistics;
    PFN_vkGetPipelineExecutableInternalRepresentationsKHR get_representations;
} child;

typedef struct header {
    int ok;
    char error[240];
    char driver[96];
} header;

static void say(char *buf, size_t size, const char *what, VkResult r)
{
    snprintf(buf, size, "%s failed (VkResult %d)", what, (int)r);
}

static int make_device(child *c, header *h)
{
    VkApplicationInfo app = {.sType = VK_STRUCTURE_TYPE_APPLICATION_INFO,
                             .pApplicationName = "glint gpu",
                             .apiVersion = VK_API_VERSION_1_2};
    VkInstanceCreateInfo ici = {.sType = VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO,
                                .pApplicationInfo = &app};
    VkResult r = vkCreateInstance(&ici, NULL, &c->instance);
    if (r != VK_SUCCESS) {
        say(h->error, sizeof h->error, "vkCreateInstance", r);
        return -1;
    }
    VkPhysicalDevice pd[8];
    uint32_t n = 8;
    r = vkEnumeratePhysicalDevices(c->instance, &n, pd);
    if ((r != VK_SUCCESS && r != VK_INCOMPLETE) || n == 0) {
        snprintf(h->error, sizeof h->error, "the driver offers no device");
        return -1;
    }
    VkPhysicalDevice chosen = VK_NULL_HANDLE;
    for (uint32_t i = 0; i < n && !chosen; i++) {
        VkPhysicalDeviceDriverProperties dp = {
            .sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_DRIVER_PROPERTIES};
        VkPhysicalDeviceProperties2 p2 = {.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROPERTIES_2,
                                          .pNext = &dp};
        vkGetPhysicalDeviceProperties2(pd[i], &p2);
        if (dp.driverID != VK_DRIVER_ID_MESA_RADV)
            continue;
        chosen = pd[i];
        if (snprintf(h->driver, sizeof h->driver, "%s, %s", dp.driverName, dp.driverInfo) < 0)
            h->driver[0] = '\0';
    }
    if (!chosen) {
        snprintf(h->error, sizeof h->error, "no RADV device among the driver's %u", n);
        return -1;
    }
    VkPhysicalDevicePipelineExecutablePropertiesFeaturesKHR feature = {
        .sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PIPELINE_EXECUTABLE_PROPERTIES_FEATURES_KHR,
        .pipelineExecutableInfo = VK_TRUE};
    float priority = 1.0f;
    VkDeviceQueueCreateInfo queue = {.sType = VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO,
                                     .queueCount = 1,
                                     .pQueuePriorities = &priority};
    const char *ext = VK_KHR_PIPELINE_EXECUTABLE_PROPERTIES_EXTENSION_NAME;
    VkDeviceCreateInfo dci = {.sType = VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO,
                              .pNext = &feature,
                              .queueCreateInfoCount = 1,
                              .pQueueCreateInfos = &queue,
                              .enabledExtensionCount = 1,
                              .ppEnabledExtensionNames = &ext};
    r = vkCreateDevice(chosen, &dci, NULL, &c->device);
    if (r != VK_SUCCESS) {
        say(h->error, sizeof h->error, "vkCreateDevice (with pipeline executable properties)", r);
        return -1;
    }
    c->get_executables = (PFN_vkGetPipelineExecutablePropertiesKHR)vkGetDeviceProcAddr(
        c->device, "vkGetPipelineExecutablePropertiesKHR");
    c->get_statistics = (PFN_vkGetPipelineExecutableStatisticsKHR)vkGetDeviceProcAddr(
        c->device, "vkGetPipelineExecutableStatisticsKHR");
    c->get_representations = (PFN_vkGetPipelineExecutableInternalRepresentationsKHR)
        vkGetDeviceProcAddr(c->device, "vkGetPipelineExecutableInternalRepresentationsKHR");
    if (!c->get_executables || !c->get_statistics || !c->get_representations) {
        snprintf(h->error, sizeof h->error, "the driver lacks VK_KHR_pipeline_executable_properties");
        return -1;
    }

    /* compute: c in, results out, n a push constant */
    VkDescriptorSetLayoutBinding cb[2] = {
        {0, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1, VK_SHADER_STAGE_COMPUTE_BIT, NULL},
        {1, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1, VK_SHADER_STAGE_COMPUTE_BIT, NULL}};
    VkDescriptorSetLayoutCreateInfo cl = {.sType = VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO,
                                          .bindingCount = 2,
                                          .pBindings = cb};
    VkPushConstantRange push = {VK_SHADER_STAGE_COMPUTE_BIT, 0, 16};
    /* graphics: the program's default uniform block (glslang puts the
     * plain uniforms there, auto-bound in set 0) */
    VkDescriptorSetLayoutBinding gb[4];
    for (uint32_t i = 0; i < 4; i++)
        gb[i] = (VkDescriptorSetLayoutBinding){i, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, 1,
                                               VK_SHADER_STAGE_ALL_GRAPHICS, NULL};
    VkDescriptorSetLayoutCreateInfo gl = {.sType = VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO,
                                          .bindingCount = 4,
                                          .pBindings = gb};
    if (vkCreateDescriptorSetLayout(c->device, &cl, NULL, &c->compute_set) != VK_SUCCESS ||
        vkCreateDescriptorSetLayout(c->device, &gl, NULL, &c->graphics_set) != VK_SUCCESS) {
        snprintf(h->error, sizeof h->error, "vkCreateDescriptorSetLayout failed");
        return -1;
    }
    VkPipelineLayoutCreateInfo cpl = {.sType = VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO,
                                      .setLayoutCount = 1,
                                      .pSetLayouts = &c->compute_set,
                                      .pushConstantRangeCount = 1,
                                      .pPushConstantRanges = &push};
    VkPipelineLayoutCreateInfo gpl = {.sType = VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO,
                                      .setLayoutCount = 1,
                                      .pSetLayouts = &c->graphics_set};
    if (vkCreatePipelineLayout(c->device, &cpl, NULL, &c->compute_layout) != VK_SUCCESS ||
        vkCreatePipelineLayout(c->device, &gpl, NULL, &c->graphics_layout) != VK_SUCCESS) {
        snprintf(h->error, sizeof h->error, "vkCreatePipelineLayout failed");
        return -1;
    }
    VkAttachmentDescription colour = {
        .format = VK_FORMAT_R16G16B16A16_SFLOAT,
        .samples = VK_SAMPLE_COUNT_1_BIT,
        .loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR,
        .storeOp = VK_ATTACHMENT_STORE_OP_STORE,
        .stencilLoadOp = VK_ATTACHMENT_LOAD_OP_DONT_CARE,
        .stencilStoreOp = VK_ATTACHMENT_STORE_OP_DONT_CARE,
        .initialLayout = VK_IMAGE_LAYOUT_UNDEFINED,
        .finalLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL};
    VkAttachmentReference ref = {0, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL};
    VkSubpassDescription sub = {.pipelineBindPoint = VK_PIPELINE_BIND_POINT_GRAPHICS,
                                .colorAttachmentCount = 1,
                                .pColorAttachments = &ref};
    VkRenderPassCreateInfo rp = {.sType = VK_STRUCTURE_TYPE_RENDER_PASS_CREATE_INFO,
                                 .attachmentCount = 1,
                                 .pAttachments = &colour,
                                 .subpassCount = 1,
                                 .pSubpasses = &sub};
    if (vkCreateRenderPass(c->device, &rp, NULL, &c->pass) != VK_SUCCESS) {
        snprintf(h->error, sizeof h->error, "vkCreateRenderPass failed");
        return -1;
    }
    return 0;
}

static VkShaderModule module_of(child *c, const glint__spirv *s)
{
    VkShaderModuleCreateInfo info = {.sType = VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO,
                                     .codeSize = s->words * sizeof(uint32_t),
                                     .pCode = s->code};
    VkShaderModule m = VK_NULL_HANDLE;
    if (vkCreateShaderModule(c->device, &info, NULL, &m) != VK_SUCCESS)
        return VK_NULL_HANDLE;
    return m;
}

static const VkPipelineCreateFlags capture =
    VK_PIPELINE_CREATE_CAPTURE_STATISTICS_BIT_KHR |
    VK_PIPELINE_CREATE_CAPTURE_INTERNAL_REPRESENTATIONS_BIT_KHR;

static VkResult graphics_pipeline(child *c, VkShaderModule vs, VkShaderModule fs,
                                  VkPipeline *out)
{
    VkPipelineShaderStageCreateInfo stages[2] = {
        {.sType = VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO,
         .stage = VK_SHADER_STAGE_VERTEX_BIT,
         .module = vs,
         .pName = "main"},
        {.sType = VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO,
         .stage = VK_SHADER_STAGE_FRAGMENT_BIT,
         .module = fs,
         .pName = "main"}};
    VkVertexInputBindingDescription vb = {0, 24, VK_VERTEX_INPUT_RATE_VERTEX};
    VkVertexInputAttributeDescription va[2] = {{0, 0, VK_FORMAT_R32G32B32_SFLOAT, 0},
                                               {1, 0, VK_FORMAT_R32G32B32_SFLOAT, 12}};
    VkPipelineVertexInputStateCreateInfo vi = {
        .sType = VK_STRUCTURE_TYPE_PIPELINE_VERTEX_INPUT_STATE_CREATE_INFO,
        .vertexBindingDescriptionCount = 1,
        .pVertexBindingDescriptions = &vb,
        .vertexAttributeDescriptionCount = 2,
        .pVertexAttributeDescriptions = va};
    VkPipelineInputAssemblyStateCreateInfo ia = {
        .sType = VK_STRUCTURE_TYPE_PIPELINE_INPUT_ASSEMBLY_STATE_CREATE_INFO,
        .topology = VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST};
    VkViewport vp = {0, 0, 64, 64, 0, 1};
    VkRect2D sc = {{0, 0}, {64, 64}};
    VkPipelineViewportStateCreateInfo vps = {
        .sType = VK_STRUCTURE_TYPE_PIPELINE_VIEWPORT_STATE_CREATE_INFO,
        .viewportCount = 1,
        .pViewports = &vp,
        .scissorCount = 1,
        .pScissors = &sc};
    VkPipelineRasterizationStateCreateInfo rs = {
        .sType = VK_STRUCTURE_TYPE_PIPELINE_RASTERIZATION_STATE_CREATE_INFO,
        .polygonMode = VK_POLYGON_MODE_FILL,
        .cullMode = VK_CULL_MODE_NONE,
        .frontFace = VK_FRONT_FACE_COUNTER_CLOCKWISE,
        .lineWidth = 1.0f};
    VkPipelineMultisampleStateCreateInfo ms = {
        .sType = VK_STRUCTURE_TYPE_PIPELINE_MULTISAMPLE_STATE_CREATE_INFO,
        .rasterizationSamples = VK_SAMPLE_COUNT_1_BIT};
    VkPipelineColorBlendAttachmentState blend = {.colorWriteMask = 0xf};
    VkPipelineColorBlendStateCreateInfo cb = {
        .sType = VK_STRUCTURE_TYPE_PIPELINE_COLOR_BLEND_STATE_CREATE_INFO,
        .attachmentCount = 1,
        .pAttachments = &blend};
    VkGraphicsPipelineCreateInfo info = {.sType = VK_STRUCTURE_TYPE_GRAPHICS_PIPELINE_CREATE_INFO,
                                         .flags = capture,
                                         .stageCount = 2,
                                         .pStages = stages,
                                         .pVertexInputState = &vi,
                                         .pInputAssemblyState = &ia,
                                         .pViewportState = &vps,
                                         .pRasterizationState = &rs,
                                         .pMultisampleState = &ms,
                                         .pColorBlendState = &cb,
                                         .layout = c->graphics_layout,
                                         .renderPass = c->pass};
    return vkCreateGraphicsPipelines(c->device, VK_NULL_HANDLE, 1, &info, NULL, out);
}

static uint64_t stat_value(const VkPipelineExecutableStatisticKHR *s)
{
    switch (s->format) {
    case VK_PIPELINE_EXECUTABLE_STATISTIC_FORMAT_BOOL32_KHR: return s->value.b32;
    case VK_PIPELINE_EXECUTABLE_STATISTIC_FORMAT_INT64_KHR:
        return s->value.i64 < 0 ? 0 : (uint64_t)s->value.i64;
    case VK_PIPELINE_EXECUTABLE_STATISTIC_FORMAT_UINT64_KHR: return s->value.u64;
    case VK_PIPELINE_EXECUTABLE_STATISTIC_FORMAT_FLOAT64_KHR:
        return s->value.f64 < 0 ? 0 : (uint64_t)(s->value.f64 + 0.5);
    default: return 0;
    }
}

/* The statistics and assembly of the pipeline's executable for `stage`. */
static void read_executable(child *c, VkPipeline pipeline, VkShaderStageFlags stage, int want,
                            glint__radv_result *res)
{
    VkPipelineInfoKHR pi = {.sType = VK_STRUCTURE_TYPE_PIPELINE_INFO_KHR, .pipeline = pipeline};
    VkPipelineExecutablePropertiesKHR props[8];
    uint32_t n = 8;
    for (uint32_t i = 0; i < n; i++)
        props[i] = (VkPipelineExecutablePropertiesKHR){
            .sType = VK_STRUCTURE_TYPE_PIPELINE_EXECUTABLE_PROPERTIES_KHR};
    if (c->get_executables(c->device, &pi, &n, props) < 0) {
        snprintf(res->error, sizeof res->error, "vkGetPipelineExecutablePropertiesKHR failed");
        return;
    }
    uint32_t e = n;
    for (uint32_t i = 0; i < n; i++)
        if (props[i].stages & stage) {
            e = i;
            break;
        }
    if (e == n) {
        snprintf(res->error, sizeof res->error, "the pipeline has no executable for the stage");
        return;
    }
    res->subgroup = props[e].subgroupSize;
    VkPipelineExecutableInfoKHR ei = {.sType = VK_STRUCTURE_TYPE_PIPELINE_EXECUTABLE_INFO_KHR,
                                      .pipeline = pipeline,
                                      .executableIndex = e};
    VkPipelineExecutableStatisticKHR st[64];
    uint32_t ns = 64;
    for (uint32_t i = 0; i < ns; i++)
        st[i] = (VkPipelineExecutableStatisticKHR){
            .sType = VK_STRUCTURE_TYPE_PIPELINE_EXECUTABLE_STATISTIC_KHR};
    if (c->get_statistics(c->device, &ei, &ns, st) < 0) {
        snprintf(res->error, sizeof res->error, "vkGetPipelineExecutableStatisticsKHR failed");
        return;
    }
    uint64_t vgprs = 0, sgprs = 0, pre_v = 0, pre_s = 0;
    int have_pre_v = 0, have_pre_s = 0, have_latency = 0;
    for (uint32_t i = 0; i < ns; i++) {
        const char *name = st[i].name;
        uint64_t v = stat_value(&st[i]);
        if (strcmp(name, "Code size") == 0)
            res->code_size = v;
        else if (strcmp(name, "Instructions") == 0)
            res->instructions = v;
        else if (strcmp(name, "Branches") == 0)
            res->branches = v;
        else if (strcmp(name, "Latency") == 0)
            res->latency = v, have_latency = 1;
        else if (strcmp(name, "Inverse Throughput") == 0)
            res->throughput = v;
        else if (strcmp(name, "VGPRs") == 0)
            vgprs = v;
        else if (strcmp(name, "SGPRs") == 0)
            sgprs = v;
        else if (strcmp(name, "Pre-Sched VGPRs") == 0)
            pre_v = v, have_pre_v = 1;
        else if (strcmp(name, "Pre-Sched SGPRs") == 0)
            pre_s = v, have_pre_s = 1;
    }
    res->vgprs = have_pre_v ? pre_v : vgprs;
    res->sgprs = have_pre_s ? pre_s : sgprs;
    VkPipelineExecutableInternalRepresentationKHR ir[8];
    uint32_t nr = 8;
    for (uint32_t i = 0; i < nr; i++)
        ir[i] = (VkPipelineExecutableInternalRepresentationKHR){
            .sType = VK_STRUCTURE_TYPE_PIPELINE_EXECUTABLE_INTERNAL_REPRESENTATION_KHR};
    if (c->get_representations(c->device, &ei, &nr, ir) < 0) {
        snprintf(res->error, sizeof res->error, "vkGetPipelineExecutableInternalRepresentationsKHR failed");
        return;
    }
    uint32_t a = nr;
    for (uint32_t i = 0; i < nr; i++)
        if (strcmp(ir[i].name, "Assembly") == 0)
            a = i;
    if (a == nr) {
        snprintf(res->error, sizeof res->error, "the driver gave no assembly");
        return;
    }
    /* the size first, then the text (the first call fills dataSize) */
    char *text = malloc(ir[a].dataSize + 1);
    if (!text) {
        snprintf(res->error, sizeof res->error, "out of memory");
        return;
    }
    ir[a].pData = text;
    uint32_t one = a + 1;
    for (uint32_t i = 0; i < a; i++)
        ir[i].pData = NULL, ir[i].dataSize = 0;
    if (c->get_representations(c->device, &ei, &one, ir) < 0) {
        free(text);
        snprintf(res->error, sizeof res->error, "vkGetPipelineExecutableInternalRepresentationsKHR failed");
        return;
    }
    text[ir[a].dataSize] = '\0';
    res->isa = glint_gpu_count_isa(text);
    if (!have_latency)
        res->latency = 0;
    if (want)
        res->assembly = text;
    else
        free(text);
    res->ok = 1;
}

static void run_job(child *c, const glint__radv_job *job, glint__radv_result *res)
{
    memset(res, 0, sizeof *res);
    VkPipeline pipeline = VK_NULL_HANDLE;
    VkResult r;
    VkShaderStageFlags stage;
    if (!job->fragment.code) {
        VkShaderModule m = module_of(c, &job->compute);
        if (!m) {
            snprintf(res->error, sizeof res->error, "vkCreateShaderModule failed");
            return;
        }
        VkComputePipelineCreateInfo info = {
            .sType = VK_STRUCTURE_TYPE_COMPUTE_PIPELINE_CREATE_INFO,
            .flags = capture,
            .stage = {.sType = VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO,
                      .stage = VK_SHADER_STAGE_COMPUTE_BIT,
                      .module = m,
                      .pName = "main"},
            .layout = c->compute_layout};
        r = vkCreateComputePipelines(c->device, VK_NULL_HANDLE, 1, &info, NULL, &pipeline);
        vkDestroyShaderModule(c->device, m, NULL);
        stage = VK_SHADER_STAGE_COMPUTE_BIT;
    } else {
        VkShaderModule vs = module_of(c, &job->vertex), fs = module_of(c, &job->fragment);
        r = vs && fs ? graphics_pipeline(c, vs, fs, &pipeline) : VK_ERROR_INITIALIZATION_FAILED;
        if (vs)
            vkDestroyShaderModule(c->device, vs, NULL);
        if (fs)
            vkDestroyShaderModule(c->device, fs, NULL);
        stage = VK_SHADER_STAGE_FRAGMENT_BIT;
    }
    if (r != VK_SUCCESS) {
        say(res->error, sizeof res->error, "creating the pipeline", r);
        return;
    }
    read_executable(c, pipeline, stage, job->want_assembly, res);
    vkDestroyPipeline(c->device, pipeline, NULL);
}

/* What a child is given: every job, and where its answers go. */
typedef struct work {
    const glint__radv_job *jobs;
    size_t count;
    int fd;
} work;

/* The child's whole life (child.h sets its environment, the family with
 * it): the device, every job; the answers into w->fd. */
static int child_main(void *ctx)
{
    const work *w = ctx;
    header h = {0};
    child c = {0};
    if (make_device(&c, &h) != 0) {
        glint__write_all(w->fd, &h, sizeof h);
        return 0;
    }
    h.ok = 1;
    if (glint__write_all(w->fd, &h, sizeof h) != 0)
        return 3;
    for (size_t j = 0; j < w->count; j++) {
        glint__radv_result res;
        run_job(&c, &w->jobs[j], &res);
        uint64_t len = res.assembly ? strlen(res.assembly) : 0;
        char *text = res.assembly;
        res.assembly = NULL;
        if (glint__write_all(w->fd, &res, sizeof res) != 0 ||
            glint__write_all(w->fd, &len, sizeof len) != 0 ||
            (len && glint__write_all(w->fd, text, (size_t)len) != 0))
            return 3;
        free(text);
    }
    return 0;
}

/* ---- in the parent ---- */

typedef struct running {
    glint__child child; /* its pid, and its stderr (noise) */
    int target;   /* index into targets[] */
    const char *family; /* the name RADV was given */
    FILE *answers;
} running;

/* A slot's child is gone: its files closed, the slot free. */
static void release(running *r)
{
    fclose(r->answers);
    r->answers = NULL;
    glint__child_close(&r->child);
}

/* RADV's words for a family name it does not know ("radv: Unknown
 * family: gfx1100", before it aborts). */
static int unknown_family(FILE *noise)
{
    char line[512];
    if (!noise || fseek(noise, 0, SEEK_SET) != 0)
        return 0;
    while (fgets(line, sizeof line, noise))
        if (strstr(line, "Unknown family"))
            return 1;
    return 0;
}

static glint_result collect(running *r, const glint_gpu_target *t, size_t count,
                            glint__radv_result *results, char *driver, size_t driver_size,
                            int status, glint_error *err)
{
    char words[300];
    int fd = fileno(r->answers);
    header h;
    if (lseek(fd, 0, SEEK_SET) != 0 || glint__read_all(fd, &h, sizeof h) != 0) {
        glint__driver_last_line(r->child.noise, words, sizeof words);
        if (WIFSIGNALED(status))
            return glint__fail(err, GLINT_ERR_IO, "RADV stopped on %s (signal %d)%s%s", t->name,
                               WTERMSIG(status), words[0] ? ": " : "", words);
        return glint__fail(err, GLINT_ERR_IO, "RADV gave no answer for %s%s%s", t->name,
                           words[0] ? ": " : "", words);
    }
    h.error[sizeof h.error - 1] = '\0';
    h.driver[sizeof h.driver - 1] = '\0';
    if (!h.ok) {
        glint__driver_last_line(r->child.noise, words, sizeof words);
        return glint__fail(err, GLINT_ERR_IO, "RADV's null device for %s: %s%s%s", t->name,
                           h.error, words[0] ? " (" : "", words[0] ? words : "");
    }
    if (driver && !driver[0])
        snprintf(driver, driver_size, "%s", h.driver);
    for (size_t j = 0; j < count; j++) {
        glint__radv_result *res = &results[j];
        uint64_t len;
        if (glint__read_all(fd, res, sizeof *res) != 0 ||
            glint__read_all(fd, &len, sizeof len) != 0) {
            memset(res, 0, sizeof *res);
            glint__driver_last_line(r->child.noise, words, sizeof words);
            return glint__fail(err, GLINT_ERR_IO, "RADV stopped on %s after %zu of %zu shaders%s%s",
                               t->name, j, count, words[0] ? ": " : "", words);
        }
        res->assembly = NULL;
        res->error[sizeof res->error - 1] = '\0';
        if (len) {
            if (len > ((uint64_t)1 << 30) || !(res->assembly = malloc((size_t)len + 1)))
                return glint__fail(err, GLINT_ERR_NO_MEMORY, "out of memory");
            if (glint__read_all(fd, res->assembly, (size_t)len) != 0)
                return glint__fail(err, GLINT_ERR_IO, "RADV's answer for %s was cut short",
                                   t->name);
            res->assembly[len] = '\0';
        }
        if (!res->ok)
            return glint__fail(err, GLINT_ERR_IO, "RADV on %s: %s", t->name, res->error);
    }
    return GLINT_OK;
}

glint_result glint__radv_run(const glint__radv_job *jobs, size_t count, const int *targets,
                             size_t target_count, glint__radv_result *results, char *driver,
                             size_t driver_size, void (*progress)(size_t, size_t, void *),
                             void *progress_ctx, glint_error *err)
{
    char driver_file[4096];
    if (glint__radv_driver_file(driver_file, sizeof driver_file) != 0)
        return glint__fail(err, GLINT_ERR_IO, "%s", driver_file);
    memset(results, 0, target_count * count * sizeof *results);
    if (driver && driver_size)
        driver[0] = '\0';
    long cores = sysconf(_SC_NPROCESSORS_ONLN);
    size_t width = cores < 1 ? 1 : (size_t)cores;
    if (width > target_count)
        width = target_count;
    running run[32];
    memset(run, 0, sizeof run);
    if (width > 32)
        width = 32;
    /* what to start: each target by its name, then (where this Mesa knows
     * a family by another name) again by that one */
    struct {
        int target;
        const char *family;
    } queue[64];
    size_t queued = 0, started = 0, finished = 0, live = 0;
    for (size_t t = 0; t < target_count && queued < 32; t++) {
        queue[queued].target = (int)t;
        queue[queued++].family = glint_gpu_target_at((size_t)targets[t])->name;
    }
    glint_result rc = GLINT_OK;
    while (finished < target_count) {
        while (rc == GLINT_OK && live < width && started < queued) {
            running *r = NULL; /* a free slot */
            for (size_t k = 0; k < width && !r; k++)
                if (run[k].child.pid <= 0)
                    r = &run[k];
            r->target = queue[started].target;
            r->family = queue[started].family;
            const char *env[] = {"RADV_FORCE_FAMILY", r->family, "MESA_GLSL_CACHE_DISABLE", "true",
                                 NULL};
            r->answers = tmpfile();
            work w = {jobs, count, r->answers ? fileno(r->answers) : -1};
            /* the noise is needed too: it says when a family is unknown */
            int why = -1;
            if (r->answers)
                why = glint__child_start(&r->child, driver_file, env, 1, child_main, &w);
            if (why != 0) {
                if (r->answers)
                    fclose(r->answers);
                r->answers = NULL;
                const glint_gpu_target *t = glint_gpu_target_at((size_t)targets[r->target]);
                rc = why == -1 ? glint__fail(err, GLINT_ERR_IO,
                                             "cannot make a temporary file for RADV's answers")
                               : glint__fail(err, GLINT_ERR_IO, "cannot start a process for %s",
                                             t->name);
                break;
            }
            started++;
            live++;
        }
        if (live == 0)
            break;
        /* one of this call's own children, never another's: the caller
         * may have children of its own */
        int status = 0;
        pid_t done = 0;
        for (size_t k = 0; k < width && done == 0; k++)
            if (run[k].child.pid > 0) {
                pid_t w = waitpid(run[k].child.pid, &status, WNOHANG);
                if (w < 0 && errno != EINTR) {
                    done = -1;
                    break;
                }
                if (w > 0)
                    done = w;
            }
        if (done < 0) {
            rc = rc != GLINT_OK ? rc : glint__fail(err, GLINT_ERR_IO, "lost RADV's processes");
            break;
        }
        if (done == 0) {
            struct timespec tick = {0, 1000000}; /* 1 ms */
            nanosleep(&tick, NULL);
            continue;
        }
        for (size_t k = 0; k < width; k++) {
            running *r = &run[k];
            if (r->child.pid != done)
                continue;
            const glint_gpu_target *t = glint_gpu_target_at((size_t)targets[r->target]);
            int again = rc == GLINT_OK && t->also && r->family != t->also &&
                        unknown_family(r->child.noise) && queued < sizeof queue / sizeof queue[0];
            if (again) {
                queue[queued].target = r->target;
                queue[queued++].family = t->also;
            } else if (rc == GLINT_OK) {
                rc = collect(r, t, count, &results[(size_t)r->target * count], driver,
                             driver_size, status, err);
            }
            release(r);
            live--;
            if (again)
                continue;
            finished++;
            if (progress)
                progress(finished, target_count, progress_ctx);
        }
    }
    /* after a failure: the others are waited for, not left behind */
    for (size_t k = 0; k < width; k++)
        if (run[k].child.pid > 0) {
            kill(run[k].child.pid, SIGKILL);
            glint__child_wait(&run[k].child);
            release(&run[k]);
        }
    return rc;
}
