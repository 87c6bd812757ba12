/* PNG written with zlib (below), PFM by hand; images are read in
 * image_read.c. The sRGB conversions are in colour.c. */
#define _POSIX_C_SOURCE 200809L
#include <errno.h>
#include <stdatomic.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <zlib.h>
#ifdef __SSE2__
#include <emmintrin.h>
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

/* ---- the PNG writer ----
 * libspng's encoder runs on one core and, with its defaults (every filter
 * tried on every row, zlib level 6), takes longer than the render itself.
 * Here each row gets the Paeth filter (computed from the source bytes, so
 * every byte independently: no serial chain as in decoding; SSE2 where
 * there is SSE2) and the rows are deflated by zlib in segments on every
 * core, each segment its own raw deflate ending on a byte boundary (a sync
 * flush), joined into the one zlib stream PNG wants, with the Adler-32s
 * combined. zlib's run-length strategy suits the filtered rows: a flat
 * background is runs of zeros, and the shading's small residuals are what
 * its Huffman codes shrink.
 * A row equal to the one above filters to its type byte and zeros whatever
 * its colour, so a segment of ZERO_BYTES' worth of such rows is always the
 * same bytes: it is deflated once and copied wherever a run of such rows
 * holds it (half a 1080p frame of background cost more than the rest).
 * The other rows go in stripes of a fixed number of rows for a width. Both
 * depend on the image alone, never on the thread count, so the file's
 * bytes are the same on any machine. */

/* Input bytes (filter bytes included) a stripe, and a repeated block of
 * rows equal to the row above, aim at. */
enum { STRIPE_BYTES = 256 * 1024, ZERO_BYTES = 128 * 1024 };

typedef struct png_segment {
    size_t y0, y1;         /* rows [y0, y1) */
    int zero;              /* rows equal to the row above: the shared block */
    const uint8_t *data;   /* raw deflate, ending on a byte boundary */
    size_t size;
    uLong adler;           /* of the segment's filtered bytes */
    size_t in_size;
    int failed;
} png_segment;

typedef struct png_job {
    const uint8_t *rgb8;
    size_t row, rows_per_stripe, bound; /* bound: room for a stripe's deflate */
    size_t segment_count;
    png_segment *segments;
    /* every segment's deflate, one after another in the order they are
     * done: room for each at its bound, of which only what is written is
     * touched (a new page costs more than the bytes it holds) */
    uint8_t *dense;
    atomic_size_t dense_used;
    atomic_size_t next;
} png_job;

/* Rows filtered at a time before deflate takes them: a small buffer that
 * stays in the cache and whose pages are few. deflate's output is the same
 * however its input is cut. */
enum { FILTER_BYTES = 32 * 1024 };

/* One filtered row, the portable way: the filter type byte (4, Paeth),
 * then each byte less its predictor from the pixel to the left (a), above
 * (b) and above-left (c), zero outside the image. The predictor is written
 * without branches, with |p - a| = |b - c|, |p - b| = |a - c| and
 * |p - c| = |a + b - 2c| for p = a + b - c. from: the first byte to do
 * (the ones before it are done). */
static void filter_row_from(const uint8_t *restrict src, const uint8_t *restrict above,
                            size_t row, uint8_t *restrict out, size_t from)
{
    out[0] = 4;
    out++;
    if (!above) { /* nothing above: Paeth is the left neighbour */
        for (size_t i = from; i < row; i++)
            out[i] = (uint8_t)(src[i] - (i >= 3 ? src[i - 3] : 0));
        return;
    }
    for (size_t i = from; i < 3 && i < row; i++)
        out[i] = (uint8_t)(src[i] - above[i]);
    for (size_t i = from > 3 ? from : 3; i < row; i++) {
        int16_t a = src[i - 3], b = above[i], c = above[i - 3];
        int16_t pa = (int16_t)(b - c), pb = (int16_t)(a - c), pc = (int16_t)(a + b - 2 * c);
        pa = pa < 0 ? (int16_t)-pa : pa;
        pb = pb < 0 ? (int16_t)-pb : pb;
        pc = pc < 0 ? (int16_t)-pc : pc;
        int16_t pred = pa <= pb && pa <= pc ? a : pb <= pc ? b : c;
        out[i] = (uint8_t)(src[i] - pred);
    }
}

void glint__png_filter_row_portable(const uint8_t *src, const uint8_t *above, size_t row,
                                    uint8_t *out)
{
    filter_row_from(src, above, row, out, 0);
}

#ifdef __SSE2__
/* The same predictor on 16 bytes at a time in 16-bit lanes (the compiler
 * makes poor work of the scalar loop at baseline SSE2): the three choices
 * as masks, a where pa <= pb and pa <= pc, else b where pb <= pc, else c. */
static __m128i paeth_half(__m128i a, __m128i b, __m128i c)
{
    __m128i bc = _mm_sub_epi16(b, c), ac = _mm_sub_epi16(a, c);
    __m128i zero = _mm_setzero_si128();
    __m128i pc = _mm_add_epi16(bc, ac);
    __m128i pa = _mm_max_epi16(bc, _mm_sub_epi16(zero, bc));
    __m128i pb = _mm_max_epi16(ac, _mm_sub_epi16(zero, ac));
    pc = _mm_max_epi16(pc, _mm_sub_epi16(zero, pc));
    __m128i take_a = _mm_andnot_si128(_mm_or_si128(_mm_cmpgt_epi16(pa, pb),
                                                   _mm_cmpgt_epi16(pa, pc)),
                                      _mm_set1_epi16(-1));
    __m128i take_b = _mm_cmpgt_epi16(pb, pc); /* set: c, clear: b */
    __m128i bor_c = _mm_or_si128(_mm_and_si128(take_b, c), _mm_andnot_si128(take_b, b));
    return _mm_or_si128(_mm_and_si128(take_a, a), _mm_andnot_si128(take_a, bor_c));
}

static void filter_row(const uint8_t *restrict src, const uint8_t *restrict above, size_t row,
                       uint8_t *restrict out)
{
    size_t i = 3;
    if (above && row >= 3) {
        out[0] = 4;
        for (size_t k = 0; k < 3; k++)
            out[1 + k] = (uint8_t)(src[k] - above[k]);
        const __m128i zero = _mm_setzero_si128();
        for (; i + 16 <= row; i += 16) {
            __m128i va = _mm_loadu_si128((const __m128i *)(const void *)(src + i - 3));
            __m128i vb = _mm_loadu_si128((const __m128i *)(const void *)(above + i));
            __m128i vc = _mm_loadu_si128((const __m128i *)(const void *)(above + i - 3));
            __m128i lo = paeth_half(_mm_unpacklo_epi8(va, zero), _mm_unpacklo_epi8(vb, zero),
                                    _mm_unpacklo_epi8(vc, zero));
            __m128i hi = paeth_half(_mm_unpackhi_epi8(va, zero), _mm_unpackhi_epi8(vb, zero),
                                    _mm_unpackhi_epi8(vc, zero));
            __m128i x = _mm_loadu_si128((const __m128i *)(const void *)(src + i));
            _mm_storeu_si128((__m128i *)(void *)(out + 1 + i),
                             _mm_sub_epi8(x, _mm_packus_epi16(lo, hi)));
        }
    } else
        i = 0;
    filter_row_from(src, above, row, out, i);
}
#else
static void filter_row(const uint8_t *restrict src, const uint8_t *restrict above, size_t row,
                       uint8_t *restrict out)
{
    filter_row_from(src, above, row, out, 0);
}
#endif

void glint__png_filter_row(const uint8_t *src, const uint8_t *above, size_t row, uint8_t *out)
{
    filter_row(src, above, row, out);
}

/* The rows of FILTER_BYTES (at least one). */
static size_t filter_rows(size_t line)
{
    return FILTER_BYTES / line ? FILTER_BYTES / line : 1;
}

/* rows [y0, y1) into z (reset), filter_rows(line) rows at a time through
 * `filtered`, the deflate into scratch (bound bytes) ending on a sync
 * flush, then moved to the job's dense buffer. */
static void deflate_rows(png_job *job, png_segment *sg, size_t y0, size_t y1, z_stream *z,
                         uint8_t *filtered, uint8_t *scratch)
{
    size_t line = job->row + 1, step = filter_rows(line);
    sg->in_size = (y1 - y0) * line;
    sg->adler = adler32(0, NULL, 0);
    z->next_out = scratch;
    z->avail_out = (uInt)job->bound;
    int status = Z_OK;
    for (size_t at = y0; at < y1 && status == Z_OK; at += step) {
        size_t end = y1 - at < step ? y1 : at + step;
        for (size_t y = at; y < end; y++) {
            const uint8_t *src = job->rgb8 + y * job->row;
            filter_row(src, y ? src - job->row : NULL, job->row, filtered + (y - at) * line);
        }
        size_t bytes = (end - at) * line;
        sg->adler = adler32_z(sg->adler, filtered, bytes);
        z->next_in = filtered;
        z->avail_in = (uInt)bytes;
        status = deflate(z, end == y1 ? Z_SYNC_FLUSH : Z_NO_FLUSH);
        if (z->avail_in != 0)
            status = Z_BUF_ERROR;
    }
    sg->size = job->bound - z->avail_out;
    sg->failed = status != Z_OK;
    uint8_t *to = job->dense + atomic_fetch_add(&job->dense_used, sg->size);
    memcpy(to, scratch, sg->size);
    sg->data = to;
}

/* A worker: one deflate state and one stripe buffer, reused for every
 * stripe it takes (zlib's state and fresh pages cost more than a stripe's
 * compression otherwise). */
static void png_worker(size_t worker, void *ctx)
{
    (void)worker;
    png_job *job = ctx;
    uint8_t *filtered = malloc(filter_rows(job->row + 1) * (job->row + 1));
    uint8_t *scratch = malloc(job->bound);
    z_stream z = {0};
    int ready = filtered && scratch && deflateInit2(&z, 1, Z_DEFLATED, -15, 8, Z_RLE) == Z_OK;
    for (size_t k; (k = atomic_fetch_add(&job->next, 1)) < job->segment_count;) {
        png_segment *sg = &job->segments[k];
        if (sg->zero)
            continue;
        if (!ready || deflateReset(&z) != Z_OK) {
            sg->failed = 1;
            continue;
        }
        deflate_rows(job, sg, sg->y0, sg->y1, &z, filtered, scratch);
    }
    if (ready)
        deflateEnd(&z);
    free(filtered);
    free(scratch);
}

/* Whether row y (> 0) equals the row above it, for rows [k * 64, ...). */
typedef struct same_job {
    const uint8_t *rgb8;
    size_t row, height;
    uint8_t *same;
} same_job;

static void same_item(size_t k, void *ctx)
{
    same_job *job = ctx;
    size_t y1 = (k + 1) * 64 < job->height ? (k + 1) * 64 : job->height;
    for (size_t y = k > 0 ? k * 64 : 1; y < y1; y++)
        job->same[y] = !memcmp(job->rgb8 + y * job->row, job->rgb8 + (y - 1) * job->row,
                               job->row);
}

/* Cuts rows [0, height) into segments: each run of rows equal to the row
 * above gives as many blocks of zero_rows as it holds (at its end), the
 * rows between go in stripes of at most rows_per_stripe. Returns the
 * segment count. */
static size_t cut_segments(const uint8_t *same, size_t height, size_t rows_per_stripe,
                           size_t zero_rows, png_segment *sg)
{
    size_t n = 0, start = 0; /* start: the first row not yet in a segment */
    for (size_t y = 0, run; y <= height; y += run ? run : 1) {
        for (run = 0; y + run < height && same[y + run];)
            run++;
        size_t blocks = y < height ? run / zero_rows : 0;
        if (!blocks && y < height)
            continue;
        size_t end = y + run - blocks * zero_rows;
        for (size_t y1; start < end; start = y1) {
            y1 = end - start < rows_per_stripe ? end : start + rows_per_stripe;
            sg[n++] = (png_segment){.y0 = start, .y1 = y1};
        }
        for (size_t b = 0; b < blocks; b++, start += zero_rows)
            sg[n++] = (png_segment){.y0 = start, .y1 = start + zero_rows, .zero = 1};
    }
    return n;
}

/* The PNG in memory; path only names the file in messages; threads 0:
 * every core. */
static glint_result encode_png(const char *path, int width, int height, const uint8_t *rgb8,
                               unsigned threads, uint8_t **png, size_t *size, glint_error *err)
{
    *png = NULL;
    *size = 0;
    glint_result r = check_size(path, width, height, err);
    if (r != GLINT_OK)
        return r;
    png_job job = {.rgb8 = rgb8, .row = 3 * (size_t)width};
    size_t line = job.row + 1, h = (size_t)height;
    job.rows_per_stripe = STRIPE_BYTES / line ? STRIPE_BYTES / line : 1;
    size_t zero_rows = ZERO_BYTES / line ? ZERO_BYTES / line : 1;
    size_t block_rows = zero_rows > job.rows_per_stripe ? zero_rows : job.rows_per_stripe;
    /* zlib's bound for a stripe (stored blocks at worst), and room for the
     * sync flush's empty stored block */
    job.bound = (size_t)compressBound((uLong)(block_rows * line)) + 64;
    uint8_t *same = calloc(h, 1);
    job.segments = calloc(h + 1, sizeof *job.segments);
    uint8_t *filtered = malloc(filter_rows(line) * line);
    if (!same || !job.segments || !filtered) {
        free(same);
        free(job.segments);
        free(filtered);
        return glint__fail(err, GLINT_ERR_NO_MEMORY, "cannot write '%s': out of memory", path);
    }
    same_job sj = {.rgb8 = rgb8, .row = job.row, .height = h, .same = same};
    glint__parallel_for((h + 63) / 64, threads, same_item, &sj, NULL, NULL);
    job.segment_count = cut_segments(same, h, job.rows_per_stripe, zero_rows, job.segments);
    free(same);
    job.dense = malloc((job.segment_count + 1) * job.bound);
    atomic_init(&job.dense_used, 0);
    uint8_t *scratch = malloc(job.bound);
    /* the shared block of zero rows (its own rows' bytes, as any copy's),
     * and the end: an empty final block */
    z_stream z = {0};
    int failed = !job.dense || !scratch || deflateInit2(&z, 1, Z_DEFLATED, -15, 8, Z_RLE) != Z_OK;
    png_segment zero = {0}, tail = {0};
    size_t first_zero = job.segment_count;
    for (size_t k = 0; k < job.segment_count && first_zero == job.segment_count; k++)
        if (job.segments[k].zero)
            first_zero = k;
    if (!failed) {
        if (first_zero < job.segment_count)
            deflate_rows(&job, &zero, job.segments[first_zero].y0,
                         job.segments[first_zero].y1, &z, filtered, scratch);
        uint8_t *end = scratch;
        failed = zero.failed || deflateReset(&z) != Z_OK;
        z.next_in = filtered;
        z.avail_in = 0;
        z.next_out = end;
        z.avail_out = (uInt)job.bound;
        failed |= deflate(&z, Z_FINISH) != Z_STREAM_END;
        tail = (png_segment){.data = end, .size = job.bound - z.avail_out,
                             .adler = adler32(0, NULL, 0)};
        deflateEnd(&z);
    }
    free(filtered);
    for (size_t k = 0; k < job.segment_count; k++)
        if (job.segments[k].zero) {
            png_segment *sg = &job.segments[k];
            sg->data = zero.data;
            sg->size = zero.size;
            sg->adler = zero.adler;
            sg->in_size = zero.in_size;
        }
    atomic_init(&job.next, 0);
    if (!failed) {
        unsigned workers = glint__thread_count(threads, GLINT__MAX_THREADS);
        if (workers > job.segment_count)
            workers = (unsigned)job.segment_count;
        glint__parallel_for(workers, workers, png_worker, &job, NULL, NULL);
    }
    /* signature, IHDR, one IDAT a stripe and one a run of shared blocks
     * (the first with the zlib header, the last with the end and the
     * Adler-32), IEND */
    size_t total = 8 + 25 + 12 + 12 + 2 + tail.size + 4;
    uLong adler = adler32(0, NULL, 0);
    for (size_t k = 0; k < job.segment_count; k++) {
        png_segment *sg = &job.segments[k];
        failed |= sg->failed;
        total += 12 + sg->size;
        adler = adler32_combine(adler, sg->adler, (z_off_t)sg->in_size);
    }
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
        uint8_t *data = out + at + 8;
        size_t len = 0;
        /* CMF: deflate, 32 KiB window; FLG: fastest, check bits */
        data[len++] = 0x78;
        data[len++] = 0x01;
        for (size_t k = 0; k < job.segment_count; k++) {
            memcpy(data + len, job.segments[k].data, job.segments[k].size);
            len += job.segments[k].size;
            if (!(job.segments[k].zero && k + 1 < job.segment_count &&
                  job.segments[k + 1].zero)) {
                at += close_chunk(out + at, "IDAT", len);
                data = out + at + 8;
                len = 0;
            }
        }
        memcpy(data + len, tail.data, tail.size);
        len += tail.size;
        put_be32(data + len, (uint32_t)adler);
        len += 4;
        at += close_chunk(out + at, "IDAT", len);
        at += close_chunk(out + at, "IEND", 0);
        *png = out;
        *size = at;
    }
    free(job.dense);
    free(scratch);
    free(job.segments);
    if (!out)
        return glint__fail(err, GLINT_ERR_IO, "cannot write '%s': %s", path,
                           failed ? "zlib failed (out of memory?)" : "out of memory");
    return GLINT_OK;
}

glint_result glint_image_encode_png(int width, int height, const uint8_t *rgb8, uint8_t **png,
                                    size_t *size, glint_error *err)
{
    return encode_png("(memory)", width, height, rgb8, 0, png, size, err);
}

glint_result glint_image_encode_png_threads(unsigned threads, int width, int height,
                                            const uint8_t *rgb8, uint8_t **png, size_t *size,
                                            glint_error *err)
{
    return encode_png("(memory)", width, height, rgb8, threads, png, size, err);
}

glint_result glint_image_write_png(const char *path, int width, int height, const uint8_t *rgb8,
                                   glint_error *err)
{
    uint8_t *png;
    size_t size;
    glint_result r;
    if ((r = encode_png(path, width, height, rgb8, 0, &png, &size, err)) != GLINT_OK)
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
        return glint__fail(err, GLINT_ERR_NO_MEMORY, "cannot write '%s': out of memory", path);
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
