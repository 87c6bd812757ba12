/* PNG written with zlib (below), read through libspng; PFM by hand. The
 * sRGB conversions are in colour.c. */
#define _POSIX_C_SOURCE 200809L
#define _DEFAULT_SOURCE /* madvise, MADV_HUGEPAGE */
#include <errno.h>
#include <stdatomic.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <spng.h>
#include <zlib.h>
#ifdef __linux__
#include <sys/mman.h>
#endif

#include "../common/error.h"
#include "../common/parallel.h"
#include "../io/atomic.h"
#include "image.h"

static glint_result check_size(const char *path, int width, int height, glint_error *err)
{
    if (width < 1 || height < 1 || width > 65535 || height > 65535)
        return glint__fail(err, GLINT_ERR_INVALID, "cannot write '%s': size %dx%d", path, width,
                           height);
    return GLINT_OK;
}

/* A fresh page costs a fault when first touched (about 16 us in some VMs:
 * 1520 of them, 25 ms, for a 1920x1080 image's bytes, more than their
 * conversion); a 2 MiB page is one fault. Linux gives them on request. */
void *glint_image_alloc(size_t bytes)
{
#if defined(__linux__) && defined(MADV_HUGEPAGE)
    const size_t huge = (size_t)2 << 20;
    if (bytes >= huge) {
        size_t size = (bytes + huge - 1) / huge * huge;
        void *p = aligned_alloc(huge, size);
        if (p) {
            madvise(p, size, MADV_HUGEPAGE); /* advice: without it, small pages */
            return p;
        }
    }
#endif
    return malloc(bytes);
}

/* ---- linear floats to sRGB bytes on every core ---- */

enum { SRGB_BLOCK = 64 * 1024 }; /* floats an item converts */

typedef struct srgb_job {
    glint_srgb_table table;
    const float *linear;
    uint8_t *out;
    size_t count;
} srgb_job;

static void srgb_item(size_t k, void *ctx)
{
    srgb_job *job = ctx;
    size_t at = k * SRGB_BLOCK, n = job->count - at < SRGB_BLOCK ? job->count - at : SRGB_BLOCK;
    glint_srgb_table_apply(&job->table, job->linear + at, n, job->out + at);
}

void glint_image_encode_srgb_parallel(const float *linear_rgb, int width, int height,
                                      uint8_t *rgb8)
{
    srgb_job job = {.linear = linear_rgb, .out = rgb8,
                    .count = 3 * (size_t)width * (size_t)height};
    glint_srgb_table_init(&job.table);
    glint__parallel_for((job.count + SRGB_BLOCK - 1) / SRGB_BLOCK, 0, srgb_item, &job, NULL, NULL);
}

/* ---- the PNG writer ----
 * libspng's encoder runs on one core and, with its defaults (every filter
 * tried on every row, zlib level 6), takes longer than the render itself.
 * Here each row gets the Paeth filter (computed from the source bytes, so
 * every byte independently: no serial chain as in decoding) and the rows
 * are deflated by zlib in stripes on every core, each stripe its own raw
 * deflate ending on a byte boundary (a sync flush), joined into the one
 * zlib stream PNG wants, with the Adler-32s combined. zlib's run-length
 * strategy suits the filtered rows: a flat background is runs of zeros,
 * and the shading's small residuals are what its Huffman codes shrink.
 * The stripes are a fixed number of rows for a width, never a function of
 * the thread count, so the file's bytes are the same on any machine. */

/* Input bytes (filter byte included) a stripe aims at. */
enum { STRIPE_BYTES = 256 * 1024 };

typedef struct png_stripe {
    uint8_t *data; /* raw deflate, ending on a byte boundary */
    size_t size;
    uLong adler;   /* of the stripe's filtered bytes */
    size_t in_size;
    int failed;
} png_stripe;

typedef struct png_job {
    const uint8_t *rgb8;
    size_t row, rows_per_stripe, bound; /* bound: room for a stripe's deflate */
    int height;
    size_t stripe_count;
    png_stripe *stripes;
    uint8_t *arena; /* stripe k's deflate at k * bound: only what is written is touched */
    atomic_size_t next;
} png_job;

/* One filtered row: the filter type byte (4, Paeth), then each byte less
 * its predictor from the pixel to the left (a), above (b) and above-left
 * (c), zero outside the image. The predictor is written without branches,
 * with |p - a| = |b - c|, |p - b| = |a - c| and |p - c| = |a + b - 2c| for
 * p = a + b - c, so that the compiler can do many bytes at once. */
static void filter_row(const uint8_t *restrict src, const uint8_t *restrict above, size_t row,
                       uint8_t *restrict out)
{
    out[0] = 4;
    out++;
    if (!above) { /* nothing above: Paeth is the left neighbour */
        for (size_t i = 0; i < row; i++)
            out[i] = (uint8_t)(src[i] - (i >= 3 ? src[i - 3] : 0));
        return;
    }
    for (size_t i = 0; i < 3 && i < row; i++)
        out[i] = (uint8_t)(src[i] - above[i]);
    for (size_t i = 3; i < row; i++) {
        int16_t a = src[i - 3], b = above[i], c = above[i - 3];
        int16_t pa = (int16_t)(b - c), pb = (int16_t)(a - c), pc = (int16_t)(a + b - 2 * c);
        pa = pa < 0 ? (int16_t)-pa : pa;
        pb = pb < 0 ? (int16_t)-pb : pb;
        pc = pc < 0 ? (int16_t)-pc : pc;
        int16_t pred = pa <= pb && pa <= pc ? a : pb <= pc ? b : c;
        out[i] = (uint8_t)(src[i] - pred);
    }
}

/* Stripe k into z (reset) from the filtered rows in `filtered`. */
static void deflate_stripe(png_job *job, size_t k, z_stream *z, uint8_t *filtered)
{
    png_stripe *st = &job->stripes[k];
    size_t y0 = k * job->rows_per_stripe, y1 = y0 + job->rows_per_stripe;
    if (y1 > (size_t)job->height)
        y1 = (size_t)job->height;
    size_t line = job->row + 1;
    st->in_size = (y1 - y0) * line;
    for (size_t y = y0; y < y1; y++) {
        const uint8_t *src = job->rgb8 + y * job->row;
        filter_row(src, y ? src - job->row : NULL, job->row, filtered + (y - y0) * line);
    }
    st->adler = adler32_z(adler32(0, NULL, 0), filtered, st->in_size);
    int last = k + 1 == job->stripe_count;
    st->data = job->arena + k * job->bound;
    z->next_in = filtered;
    z->avail_in = (uInt)st->in_size;
    z->next_out = st->data;
    z->avail_out = (uInt)job->bound;
    int status = deflate(z, last ? Z_FINISH : Z_SYNC_FLUSH);
    st->size = job->bound - z->avail_out;
    st->failed = last ? status != Z_STREAM_END : status != Z_OK || z->avail_in != 0;
}

/* A worker: one deflate state and one stripe buffer, reused for every
 * stripe it takes (zlib's state and fresh pages cost more than a stripe's
 * compression otherwise). */
static void png_worker(size_t worker, void *ctx)
{
    (void)worker;
    png_job *job = ctx;
    uint8_t *filtered = malloc(job->rows_per_stripe * (job->row + 1));
    z_stream z = {0};
    int ready = filtered && deflateInit2(&z, 1, Z_DEFLATED, -15, 8, Z_RLE) == Z_OK;
    for (size_t k; (k = atomic_fetch_add(&job->next, 1)) < job->stripe_count;) {
        if (!ready || deflateReset(&z) != Z_OK) {
            job->stripes[k].failed = 1;
            continue;
        }
        deflate_stripe(job, k, &z, filtered);
    }
    if (ready)
        deflateEnd(&z);
    free(filtered);
}

static void put_be32(uint8_t *p, uint32_t v)
{
    p[0] = (uint8_t)(v >> 24);
    p[1] = (uint8_t)(v >> 16);
    p[2] = (uint8_t)(v >> 8);
    p[3] = (uint8_t)v;
}

/* A chunk at out: length, type, data (len bytes already at out + 8), CRC.
 * Returns the bytes it takes. */
static size_t close_chunk(uint8_t *out, const char type[4], size_t len)
{
    put_be32(out, (uint32_t)len);
    memcpy(out + 4, type, 4);
    put_be32(out + 8 + len, (uint32_t)crc32_z(crc32(0, NULL, 0), out + 4, len + 4));
    return len + 12;
}

/* The PNG in memory; path only names the file in messages. */
static glint_result encode_png(const char *path, int width, int height, const uint8_t *rgb8,
                               uint8_t **png, size_t *size, glint_error *err)
{
    *png = NULL;
    *size = 0;
    glint_result r = check_size(path, width, height, err);
    if (r != GLINT_OK)
        return r;
    png_job job = {.rgb8 = rgb8, .row = 3 * (size_t)width, .height = height};
    job.rows_per_stripe = STRIPE_BYTES / (job.row + 1);
    if (job.rows_per_stripe < 1)
        job.rows_per_stripe = 1;
    job.stripe_count = ((size_t)height + job.rows_per_stripe - 1) / job.rows_per_stripe;
    /* zlib's bound for a stripe (stored blocks at worst), and room for the
     * sync flush's empty stored block */
    job.bound = (size_t)compressBound((uLong)(job.rows_per_stripe * (job.row + 1))) + 64;
    job.stripes = calloc(job.stripe_count, sizeof *job.stripes);
    job.arena = malloc(job.stripe_count * job.bound);
    if (!job.stripes || !job.arena) {
        free(job.stripes);
        free(job.arena);
        return glint__fail(err, GLINT_ERR_IO, "cannot write '%s': out of memory", path);
    }
    atomic_init(&job.next, 0);
    unsigned workers = glint__thread_count(0, GLINT__MAX_THREADS);
    if (workers > job.stripe_count)
        workers = (unsigned)job.stripe_count;
    glint__parallel_for(workers, workers, png_worker, &job, NULL, NULL);
    /* signature, IHDR, one IDAT a stripe (the first with the zlib header,
     * the last with the Adler-32), IEND */
    size_t total = 8 + 25 + 12;
    int failed = 0;
    uLong adler = 0;
    for (size_t k = 0; k < job.stripe_count; k++) {
        png_stripe *st = &job.stripes[k];
        failed |= st->failed;
        total += 12 + st->size;
        adler = k ? adler32_combine(adler, st->adler, (z_off_t)st->in_size) : st->adler;
    }
    total += 2 + 4;
    uint8_t *out = failed ? NULL : malloc(total);
    if (out) {
        static const uint8_t signature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
        memcpy(out, signature, 8);
        size_t at = 8;
        uint8_t *ihdr = out + at + 8;
        put_be32(ihdr, (uint32_t)width);
        put_be32(ihdr + 4, (uint32_t)height);
        /* 8 bits, truecolour, deflate, adaptive filtering, no interlace */
        memcpy(ihdr + 8, (const uint8_t[5]){8, 2, 0, 0, 0}, 5);
        at += close_chunk(out + at, "IHDR", 13);
        for (size_t k = 0; k < job.stripe_count; k++) {
            uint8_t *data = out + at + 8;
            size_t len = 0;
            if (k == 0) { /* CMF: deflate, 32 KiB window; FLG: fastest, check bits */
                data[len++] = 0x78;
                data[len++] = 0x01;
            }
            memcpy(data + len, job.stripes[k].data, job.stripes[k].size);
            len += job.stripes[k].size;
            if (k + 1 == job.stripe_count) {
                put_be32(data + len, (uint32_t)adler);
                len += 4;
            }
            at += close_chunk(out + at, "IDAT", len);
        }
        at += close_chunk(out + at, "IEND", 0);
        *png = out;
        *size = at;
    }
    free(job.arena);
    free(job.stripes);
    if (!out)
        return glint__fail(err, GLINT_ERR_IO, "cannot write '%s': %s", path,
                           failed ? "zlib failed (out of memory?)" : "out of memory");
    return GLINT_OK;
}

glint_result glint_image_encode_png(int width, int height, const uint8_t *rgb8, uint8_t **png,
                                    size_t *size, glint_error *err)
{
    return encode_png("(memory)", width, height, rgb8, png, size, err);
}

glint_result glint_image_write_png(const char *path, int width, int height, const uint8_t *rgb8,
                                   glint_error *err)
{
    uint8_t *png;
    size_t size;
    glint_result r;
    if ((r = encode_png(path, width, height, rgb8, &png, &size, err)) != GLINT_OK)
        return r;
    glint_atomic_file out;
    if ((r = glint_atomic_open(&out, path, err)) != GLINT_OK) {
        free(png);
        return r;
    }
    if (fwrite(png, 1, size, out.file) != size && !out.error)
        out.error = errno ? errno : EIO;
    free(png);
    return glint_atomic_commit(&out, err);
}

glint_result glint_image_write_pfm(const char *path, int width, int height,
                                   const float *linear_rgb, glint_error *err)
{
    glint_result r = check_size(path, width, height, err);
    if (r != GLINT_OK)
        return r;
    glint_atomic_file out;
    if ((r = glint_atomic_open(&out, path, err)) != GLINT_OK)
        return r;
    fprintf(out.file, "PF\n%d %d\n-1.0\n", width, height);
    size_t row = 3 * (size_t)width;
    unsigned char *bytes = malloc(row * 4);
    if (!bytes) {
        glint_atomic_abort(&out);
        return glint__fail(err, GLINT_ERR_IO, "cannot write '%s': out of memory", path);
    }
    for (int y = height - 1; y >= 0; y--) {
        const float *src = linear_rgb + (size_t)y * row;
        for (size_t i = 0; i < row; i++) {
            uint32_t u;
            memcpy(&u, &src[i], 4);
            bytes[4 * i] = (unsigned char)(u & 0xff);
            bytes[4 * i + 1] = (unsigned char)((u >> 8) & 0xff);
            bytes[4 * i + 2] = (unsigned char)((u >> 16) & 0xff);
            bytes[4 * i + 3] = (unsigned char)(u >> 24);
        }
        if (fwrite(bytes, 4, row, out.file) != row && !out.error)
            out.error = errno ? errno : EIO;
    }
    free(bytes);
    return glint_atomic_commit(&out, err);
}

glint_result glint_image_read_png(const char *path, int *width, int *height, uint8_t **rgb8,
                                  glint_error *err)
{
    *rgb8 = NULL;
    FILE *f = fopen(path, "rb");
    if (!f)
        return glint__fail(err, GLINT_ERR_IO, "cannot read '%s': %s", path, strerror(errno));
    spng_ctx *ctx = spng_ctx_new(0);
    int status = ctx ? 0 : SPNG_EMEM;
    struct spng_ihdr ihdr;
    size_t size = 0;
    if (!status)
        status = spng_set_png_file(ctx, f);
    if (!status)
        status = spng_get_ihdr(ctx, &ihdr);
    if (!status)
        status = spng_decoded_image_size(ctx, SPNG_FMT_RGB8, &size);
    uint8_t *buf = status ? NULL : malloc(size);
    if (!status && !buf)
        status = SPNG_EMEM;
    if (!status)
        status = spng_decode_image(ctx, buf, size, SPNG_FMT_RGB8, 0);
    spng_ctx_free(ctx);
    fclose(f);
    if (status) {
        free(buf);
        return glint__fail(err, GLINT_ERR_INVALID, "cannot read '%s': %s", path,
                           spng_strerror(status));
    }
    *width = (int)ihdr.width;
    *height = (int)ihdr.height;
    *rgb8 = buf;
    return GLINT_OK;
}
