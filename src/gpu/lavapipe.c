/* Compute shaders run on lavapipe (lavapipe.h): one child process, the
 * results in memory shared with it. */
#include <signal.h>
#include <stdio.h>
#include <string.h>
#include <sys/mman.h>
#include <sys/wait.h>

#include <vulkan/vulkan.h>

#include "../common/error.h"
#include "child.h"
#include "lavapipe.h"
#include "radv.h"

int glint__lavapipe_driver_file(char *path, size_t size)
{
    return glint__vulkan_driver_file("lvp_icd", "GLINT_LAVAPIPE_DRIVER", "lavapipe", path, size);
}

/* What the child says, at the start of the shared memory. */
typedef struct answer {
    int ok;
    size_t shaders_done;
    char error[300];
    char driver[120];
} answer;

typedef struct device {
    VkInstance instance;
    VkPhysicalDevice physical;
    VkDevice device;
    VkQueue queue;
    uint32_t queue_family;
    VkBuffer buffer[2];
    VkDeviceMemory memory[2];
    void *mapped[2];
    VkDescriptorSetLayout set_layout;
    VkPipelineLayout layout;
    VkDescriptorPool pool;
    VkDescriptorSet set;
    VkCommandPool commands;
    VkFence fence;
} device;

static int fail(answer *a, const char *what, VkResult r)
{
    snprintf(a->error, sizeof a->error, "%s failed (VkResult %d)", what, (int)r);
    return -1;
}

static int make_buffer(device *d, answer *a, int k, VkDeviceSize bytes)
{
    VkBufferCreateInfo bi = {.sType = VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO,
                             .size = bytes,
                             .usage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT,
                             .sharingMode = VK_SHARING_MODE_EXCLUSIVE};
    VkResult r = vkCreateBuffer(d->device, &bi, NULL, &d->buffer[k]);
    if (r != VK_SUCCESS)
        return fail(a, "vkCreateBuffer", r);
    VkMemoryRequirements req;
    vkGetBufferMemoryRequirements(d->device, d->buffer[k], &req);
    VkPhysicalDeviceMemoryProperties mp;
    vkGetPhysicalDeviceMemoryProperties(d->physical, &mp);
    const VkMemoryPropertyFlags want =
        VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT;
    uint32_t type = mp.memoryTypeCount;
    for (uint32_t i = 0; i < mp.memoryTypeCount && type == mp.memoryTypeCount; i++)
        if ((req.memoryTypeBits & (1u << i)) && (mp.memoryTypes[i].propertyFlags & want) == want)
            type = i;
    if (type == mp.memoryTypeCount) {
        snprintf(a->error, sizeof a->error, "the driver has no host-visible coherent memory");
        return -1;
    }
    VkMemoryAllocateInfo ai = {.sType = VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO,
                               .allocationSize = req.size,
                               .memoryTypeIndex = type};
    if ((r = vkAllocateMemory(d->device, &ai, NULL, &d->memory[k])) != VK_SUCCESS)
        return fail(a, "vkAllocateMemory", r);
    if ((r = vkBindBufferMemory(d->device, d->buffer[k], d->memory[k], 0)) != VK_SUCCESS)
        return fail(a, "vkBindBufferMemory", r);
    if ((r = vkMapMemory(d->device, d->memory[k], 0, VK_WHOLE_SIZE, 0, &d->mapped[k])) !=
        VK_SUCCESS)
        return fail(a, "vkMapMemory", r);
    return 0;
}

static int make_device(device *d, answer *a, size_t count)
{
    VkApplicationInfo app = {.sType = VK_STRUCTURE_TYPE_APPLICATION_INFO,
                             .pApplicationName = "glint shader --check",
                             .apiVersion = VK_API_VERSION_1_1};
    VkInstanceCreateInfo ici = {.sType = VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO,
                                .pApplicationInfo = &app};
    VkResult r = vkCreateInstance(&ici, NULL, &d->instance);
    if (r != VK_SUCCESS)
        return fail(a, "vkCreateInstance", r);
    VkPhysicalDevice pd[8];
    uint32_t n = 8;
    r = vkEnumeratePhysicalDevices(d->instance, &n, pd);
    if ((r != VK_SUCCESS && r != VK_INCOMPLETE) || n == 0) {
        snprintf(a->error, sizeof a->error, "the driver offers no device");
        return -1;
    }
    for (uint32_t i = 0; i < n && !d->physical; i++) {
        VkPhysicalDeviceDriverProperties dp = {
            .sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_DRIVER_PROPERTIES};
        VkPhysicalDeviceProperties2 p2 = {.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROPERTIES_2,
                                          .pNext = &dp};
        vkGetPhysicalDeviceProperties2(pd[i], &p2);
        if (dp.driverID != VK_DRIVER_ID_MESA_LLVMPIPE)
            continue;
        d->physical = pd[i];
        if (snprintf(a->driver, sizeof a->driver, "%s, %s", p2.properties.deviceName,
                     dp.driverInfo) < 0)
            a->driver[0] = '\0';
    }
    if (!d->physical) {
        snprintf(a->error, sizeof a->error, "no lavapipe device among the driver's %u", n);
        return -1;
    }
    VkQueueFamilyProperties qf[8];
    uint32_t nq = 8;
    vkGetPhysicalDeviceQueueFamilyProperties(d->physical, &nq, qf);
    d->queue_family = nq;
    for (uint32_t i = 0; i < nq && d->queue_family == nq; i++)
        if (qf[i].queueFlags & VK_QUEUE_COMPUTE_BIT)
            d->queue_family = i;
    if (d->queue_family == nq) {
        snprintf(a->error, sizeof a->error, "the device has no compute queue");
        return -1;
    }
    float priority = 1.0f;
    VkDeviceQueueCreateInfo queue = {.sType = VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO,
                                     .queueFamilyIndex = d->queue_family,
                                     .queueCount = 1,
                                     .pQueuePriorities = &priority};
    VkDeviceCreateInfo dci = {.sType = VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO,
                              .queueCreateInfoCount = 1,
                              .pQueueCreateInfos = &queue};
    if ((r = vkCreateDevice(d->physical, &dci, NULL, &d->device)) != VK_SUCCESS)
        return fail(a, "vkCreateDevice", r);
    vkGetDeviceQueue(d->device, d->queue_family, 0, &d->queue);
    if (make_buffer(d, a, 0, count * sizeof(float)) != 0 ||
        make_buffer(d, a, 1, count * sizeof(float)) != 0)
        return -1;

    VkDescriptorSetLayoutBinding b[2] = {
        {0, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1, VK_SHADER_STAGE_COMPUTE_BIT, NULL},
        {1, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1, VK_SHADER_STAGE_COMPUTE_BIT, NULL}};
    VkDescriptorSetLayoutCreateInfo sl = {.sType = VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO,
                                          .bindingCount = 2,
                                          .pBindings = b};
    if ((r = vkCreateDescriptorSetLayout(d->device, &sl, NULL, &d->set_layout)) != VK_SUCCESS)
        return fail(a, "vkCreateDescriptorSetLayout", r);
    VkPushConstantRange push = {VK_SHADER_STAGE_COMPUTE_BIT, 0, 16};
    VkPipelineLayoutCreateInfo pl = {.sType = VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO,
                                     .setLayoutCount = 1,
                                     .pSetLayouts = &d->set_layout,
                                     .pushConstantRangeCount = 1,
                                     .pPushConstantRanges = &push};
    if ((r = vkCreatePipelineLayout(d->device, &pl, NULL, &d->layout)) != VK_SUCCESS)
        return fail(a, "vkCreatePipelineLayout", r);
    VkDescriptorPoolSize ps = {VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 2};
    VkDescriptorPoolCreateInfo pi = {.sType = VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO,
                                     .maxSets = 1,
                                     .poolSizeCount = 1,
                                     .pPoolSizes = &ps};
    if ((r = vkCreateDescriptorPool(d->device, &pi, NULL, &d->pool)) != VK_SUCCESS)
        return fail(a, "vkCreateDescriptorPool", r);
    VkDescriptorSetAllocateInfo dsa = {.sType = VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO,
                                       .descriptorPool = d->pool,
                                       .descriptorSetCount = 1,
                                       .pSetLayouts = &d->set_layout};
    if ((r = vkAllocateDescriptorSets(d->device, &dsa, &d->set)) != VK_SUCCESS)
        return fail(a, "vkAllocateDescriptorSets", r);
    VkDescriptorBufferInfo info[2] = {{d->buffer[0], 0, VK_WHOLE_SIZE},
                                      {d->buffer[1], 0, VK_WHOLE_SIZE}};
    VkWriteDescriptorSet w[2];
    for (uint32_t k = 0; k < 2; k++)
        w[k] = (VkWriteDescriptorSet){.sType = VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET,
                                      .dstSet = d->set,
                                      .dstBinding = k,
                                      .descriptorCount = 1,
                                      .descriptorType = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER,
                                      .pBufferInfo = &info[k]};
    vkUpdateDescriptorSets(d->device, 2, w, 0, NULL);
    VkCommandPoolCreateInfo cp = {.sType = VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO,
                                  .flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT,
                                  .queueFamilyIndex = d->queue_family};
    if ((r = vkCreateCommandPool(d->device, &cp, NULL, &d->commands)) != VK_SUCCESS)
        return fail(a, "vkCreateCommandPool", r);
    VkFenceCreateInfo fi = {.sType = VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
    if ((r = vkCreateFence(d->device, &fi, NULL, &d->fence)) != VK_SUCCESS)
        return fail(a, "vkCreateFence", r);
    return 0;
}

/* One shader at every n; the results into out[k * count + i]. */
static int run_shader(device *d, answer *a, const glint__spirv *code, size_t count,
                      const float *n, size_t n_count, float *out)
{
    VkShaderModuleCreateInfo mi = {.sType = VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO,
                                   .codeSize = code->words * sizeof(uint32_t),
                                   .pCode = code->code};
    VkShaderModule module;
    VkResult r = vkCreateShaderModule(d->device, &mi, NULL, &module);
    if (r != VK_SUCCESS)
        return fail(a, "vkCreateShaderModule", r);
    /* a dispatch has at most 65535 workgroups: the rest from a base */
    VkComputePipelineCreateInfo ci = {
        .sType = VK_STRUCTURE_TYPE_COMPUTE_PIPELINE_CREATE_INFO,
        .flags = VK_PIPELINE_CREATE_DISPATCH_BASE_BIT,
        .stage = {.sType = VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO,
                  .stage = VK_SHADER_STAGE_COMPUTE_BIT,
                  .module = module,
                  .pName = "main"},
        .layout = d->layout};
    VkPipeline pipeline;
    r = vkCreateComputePipelines(d->device, VK_NULL_HANDLE, 1, &ci, NULL, &pipeline);
    vkDestroyShaderModule(d->device, module, NULL);
    if (r != VK_SUCCESS)
        return fail(a, "vkCreateComputePipelines", r);
    VkCommandBufferAllocateInfo cba = {.sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO,
                                       .commandPool = d->commands,
                                       .level = VK_COMMAND_BUFFER_LEVEL_PRIMARY,
                                       .commandBufferCount = 1};
    VkCommandBuffer cb;
    if ((r = vkAllocateCommandBuffers(d->device, &cba, &cb)) != VK_SUCCESS) {
        vkDestroyPipeline(d->device, pipeline, NULL);
        return fail(a, "vkAllocateCommandBuffers", r);
    }
    int rc = 0;
    uint32_t groups = (uint32_t)(count / 64);
    for (size_t k = 0; k < n_count && rc == 0; k++) {
        VkCommandBufferBeginInfo bi = {.sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO,
                                       .flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT};
        vkResetCommandBuffer(cb, 0);
        vkBeginCommandBuffer(cb, &bi);
        vkCmdBindPipeline(cb, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline);
        vkCmdBindDescriptorSets(cb, VK_PIPELINE_BIND_POINT_COMPUTE, d->layout, 0, 1, &d->set, 0,
                                NULL);
        vkCmdPushConstants(cb, d->layout, VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(float), &n[k]);
        for (uint32_t g = 0; g < groups; g += 65535u) {
            uint32_t these = groups - g < 65535u ? groups - g : 65535u;
            vkCmdDispatchBase(cb, g, 0, 0, these, 1, 1);
        }
        vkEndCommandBuffer(cb);
        VkSubmitInfo si = {.sType = VK_STRUCTURE_TYPE_SUBMIT_INFO,
                           .commandBufferCount = 1,
                           .pCommandBuffers = &cb};
        vkResetFences(d->device, 1, &d->fence);
        if ((r = vkQueueSubmit(d->queue, 1, &si, d->fence)) != VK_SUCCESS ||
            (r = vkWaitForFences(d->device, 1, &d->fence, VK_TRUE, UINT64_MAX)) != VK_SUCCESS) {
            rc = fail(a, "running the shader", r);
            break;
        }
        memcpy(out + k * count, d->mapped[1], count * sizeof(float));
    }
    vkFreeCommandBuffers(d->device, d->commands, 1, &cb);
    vkDestroyPipeline(d->device, pipeline, NULL);
    return rc;
}

/* What the child is given: glint__lavapipe_run's arguments, the answer
 * and the results in the shared memory. */
typedef struct work {
    const glint__spirv *shaders;
    size_t shader_count;
    const float *c;
    size_t count;
    const float *n;
    size_t n_count;
    answer *a;
    float *out;
} work;

/* The child's whole life (child.h sets its environment): the device,
 * every shader; what it says in w->a, whatever it exits with. */
static int child_main(void *ctx)
{
    const work *w = ctx;
    answer *a = w->a;
    device d = {0};
    if (make_device(&d, a, w->count) != 0)
        return 0;
    memcpy(d.mapped[0], w->c, w->count * sizeof(float));
    for (size_t s = 0; s < w->shader_count; s++) {
        if (run_shader(&d, a, &w->shaders[s], w->count, w->n, w->n_count,
                       w->out + s * w->n_count * w->count) != 0) {
            char what[200];
            memcpy(what, a->error, sizeof what - 1);
            what[sizeof what - 1] = '\0';
            snprintf(a->error, sizeof a->error, "shader %zu of %zu: %.200s", s + 1,
                     w->shader_count, what);
            return 0;
        }
        a->shaders_done = s + 1;
    }
    a->ok = 1;
    return 0;
}

glint_result glint__lavapipe_run(const glint__spirv *shaders, size_t shader_count, const float *c,
                                 size_t count, const float *n, size_t n_count, float *out,
                                 char *driver, size_t driver_size, glint_error *err)
{
    char driver_file[4096];
    if (glint__lavapipe_driver_file(driver_file, sizeof driver_file) != 0)
        return glint__fail(err, GLINT_ERR_IO, "%s", driver_file);
    if (count == 0 || count % 64 != 0 || count > ((size_t)1 << 28))
        return glint__fail(err, GLINT_ERR_INVALID, "lavapipe: %zu values (a multiple of 64 wanted)",
                           count);
    size_t results = shader_count * n_count * count;
    size_t bytes = sizeof(answer) + results * sizeof(float);
    void *shared = mmap(NULL, bytes, PROT_READ | PROT_WRITE, MAP_SHARED | MAP_ANONYMOUS, -1, 0);
    if (shared == MAP_FAILED)
        return glint__fail(err, GLINT_ERR_NO_MEMORY, "out of memory (%zu bytes for the results)",
                           bytes);
    answer *a = shared;
    memset(a, 0, sizeof *a);
    float *got = (float *)(void *)((char *)shared + sizeof(answer));
    work w = {shaders, shader_count, c, count, n, n_count, a, got};
    glint__child child;
    /* without a file for the driver's words the check still runs */
    if (glint__child_start(&child, driver_file, NULL, 0, child_main, &w) != 0) {
        munmap(shared, bytes);
        return glint__fail(err, GLINT_ERR_IO, "cannot start a process for lavapipe");
    }
    int status = glint__child_wait(&child);
    char words[300];
    glint__driver_last_line(child.noise, words, sizeof words);
    glint__child_close(&child);
    glint_result rc = GLINT_OK;
    a->error[sizeof a->error - 1] = '\0';
    a->driver[sizeof a->driver - 1] = '\0';
    if (WIFSIGNALED(status))
        rc = glint__fail(err, GLINT_ERR_IO, "lavapipe stopped (signal %d) after %zu of %zu shaders%s%s",
                         WTERMSIG(status), a->shaders_done, shader_count, words[0] ? ": " : "",
                         words);
    else if (!a->ok)
        rc = glint__fail(err, GLINT_ERR_IO, "lavapipe: %s%s%s%s",
                         a->error[0] ? a->error : "no answer", words[0] ? " (" : "", words,
                         words[0] ? ")" : "");
    else {
        memcpy(out, got, results * sizeof(float));
        if (driver && driver_size)
            snprintf(driver, driver_size, "%s", a->driver);
    }
    munmap(shared, bytes);
    return rc;
}
