/* The shading of a tile's covered samples: the normal and position
 * interpolated, then ambient, Lambert diffuse and the specular lobe of
 * each light, in f32, VW samples at a time in structure-of-arrays form.
 * The one place the renderer calls the lobe layer (the model's batch
 * form, one call per light and group). */
#include <math.h>
#include <string.h>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "raster_internal.h"

/* Only correctly rounded operations (+ - * / sqrt, compares and selects), no
 * FMA (the build does not contract) and no reciprocal estimates: a sample's
 * value is the same in a vector lane and in the scalar form, so it depends
 * on the scene alone. */
#if defined(__SSE2__)
typedef __m128 vf;
typedef __m128 vm;
static inline vf vload(const float *p) { return _mm_loadu_ps(p); }
static inline void vstore(float *p, vf a) { _mm_storeu_ps(p, a); }
static inline vf vset(float a) { return _mm_set1_ps(a); }
static inline vf vadd(vf a, vf b) { return _mm_add_ps(a, b); }
static inline vf vsub(vf a, vf b) { return _mm_sub_ps(a, b); }
static inline vf vmul(vf a, vf b) { return _mm_mul_ps(a, b); }
static inline vf vdiv(vf a, vf b) { return _mm_div_ps(a, b); }
static inline vf vsqrt(vf a) { return _mm_sqrt_ps(a); }
static inline vm vgt(vf a, vf b) { return _mm_cmpgt_ps(a, b); }
static inline vf vsel(vm m, vf a, vf b) { return _mm_or_ps(_mm_and_ps(m, a), _mm_andnot_ps(m, b)); }
/* a > b ? a : b, b when either is NaN */
static inline vf vmax(vf a, vf b) { return _mm_max_ps(a, b); }
#else
typedef float vf;
typedef int vm;
static inline vf vload(const float *p) { return *p; }
static inline void vstore(float *p, vf a) { *p = a; }
static inline vf vset(float a) { return a; }
static inline vf vadd(vf a, vf b) { return a + b; }
static inline vf vsub(vf a, vf b) { return a - b; }
static inline vf vmul(vf a, vf b) { return a * b; }
static inline vf vdiv(vf a, vf b) { return a / b; }
static inline vf vsqrt(vf a) { return sqrtf(a); }
static inline vm vgt(vf a, vf b) { return a > b; }
static inline vf vsel(vm m, vf a, vf b) { return m ? a : b; }
static inline vf vmax(vf a, vf b) { return a > b ? a : b; }
#endif
#if defined(__SSE2__)
enum { STEP = 4 };
#else
enum { STEP = 1 };
#endif

static inline vf vdot(vf ax, vf ay, vf az, vf bx, vf by, vf bz)
{
    return vadd(vadd(vmul(ax, bx), vmul(ay, by)), vmul(az, bz));
}

/* (x, y, z) made unit (one division, three products); left as it is when
 * its length is 0. */
static inline void vnormalize(vf *x, vf *y, vf *z)
{
    vf len = vsqrt(vdot(*x, *y, *z, *x, *y, *z));
    vm ok = vgt(len, vset(0.0f));
    vf inv = vdiv(vset(1.0f), len);
    *x = vsel(ok, vmul(*x, inv), *x);
    *y = vsel(ok, vmul(*y, inv), *y);
    *z = vsel(ok, vmul(*z, inv), *z);
}

/* The interpolated normal and position of each covered sample; gathers
 * the covered samples' indices and groups. Returns how many. */
NOINLINE static size_t gather_samples(const scene *s, tile_buffers *b, size_t count)
{
    /* local copies: the byte stores to group[] could otherwise alias
     * every pointer, which would be loaded again for each sample */
    float *restrict px = b->f[F_PX], *restrict py = b->f[F_PY], *restrict pz = b->f[F_PZ];
    float *restrict nx = b->f[F_NX], *restrict ny = b->f[F_NY], *restrict nz = b->f[F_NZ];
    int32_t *restrict sample = b->sample;
    uint8_t *restrict group = b->group;
    const int32_t *tri = b->tri;
    const float *inv_z = b->inv_z, *q1 = b->q1, *q2 = b->q2;
    const triangle *tris = s->tris;
    const fvert *fv = s->fv;
    size_t covered = 0;
    for (size_t i = 0; i < count; i++) {
        if (tri[i] < 0)
            continue;
        const triangle *t = &tris[tri[i]];
        const fvert *a = &fv[t->v[0]], *v1 = &fv[t->v[1]], *v2 = &fv[t->v[2]];
        float z = 1.0f / inv_z[i];
        float l1 = q1[i] * z, l2 = q2[i] * z, l0 = 1.0f - l1 - l2;
        float sign = t->back ? -1.0f : 1.0f;
        px[covered] = a->p[0] * l0 + v1->p[0] * l1 + v2->p[0] * l2;
        py[covered] = a->p[1] * l0 + v1->p[1] * l1 + v2->p[1] * l2;
        pz[covered] = a->p[2] * l0 + v1->p[2] * l1 + v2->p[2] * l2;
        nx[covered] = (a->n[0] * l0 + v1->n[0] * l1 + v2->n[0] * l2) * sign;
        ny[covered] = (a->n[1] * l0 + v1->n[1] * l1 + v2->n[1] * l2) * sign;
        nz[covered] = (a->n[2] * l0 + v1->n[2] * l1 + v2->n[2] * l2) * sign;
        sample[covered] = (int32_t)i;
        group[covered] = t->group;
        covered++;
    }
    /* the padding lanes: a unit normal facing a unit view, no NaN */
    for (size_t k = covered; k % VW; k++) {
        px[k] = py[k] = nx[k] = ny[k] = 0.0f;
        pz[k] = -1.0f;
        nz[k] = 1.0f;
    }
    return covered;
}

size_t glint__shade_tile(const scene *s, tile_buffers *b, size_t count)
{
    const shading *sh = &s->sh;
    for (size_t i = 0; i < count; i++) {
        b->rgb[3 * i] = b->rgb[3 * i + 1] = b->rgb[3 * i + 2] = GLINT_RENDER_BACKGROUND;
        b->spec[i] = 0.0f;
    }
    size_t covered = gather_samples(s, b, count);
    if (!covered)
        return 0;
    float *f[F_COUNT]; /* a local copy, which no store aliases */
    memcpy(f, b->f, sizeof f);
    const vf zero = vset(0.0f);
    const vf amb_r = vset((float)(sh->ambient * sh->diffuse.x));
    const vf amb_g = vset((float)(sh->ambient * sh->diffuse.y));
    const vf amb_b = vset((float)(sh->ambient * sh->diffuse.z));
    for (size_t k = 0; k < covered; k += STEP) {
        vf nx = vload(&f[F_NX][k]), ny = vload(&f[F_NY][k]), nz = vload(&f[F_NZ][k]);
        vnormalize(&nx, &ny, &nz);
        vstore(&f[F_NX][k], nx);
        vstore(&f[F_NY][k], ny);
        vstore(&f[F_NZ][k], nz);
        vf px = vload(&f[F_PX][k]), py = vload(&f[F_PY][k]), pz = vload(&f[F_PZ][k]);
        vf vx = vsub(zero, px), vy = vsub(zero, py), vz = vsub(zero, pz);
        vnormalize(&vx, &vy, &vz);
        vstore(&f[F_VX][k], vx);
        vstore(&f[F_VY][k], vy);
        vstore(&f[F_VZ][k], vz);
        vstore(&f[F_R][k], amb_r);
        vstore(&f[F_G][k], amb_g);
        vstore(&f[F_B][k], amb_b);
        vstore(&f[F_SPEC][k], zero);
    }
    for (size_t li = 0; li < sh->light_count; li++) {
        const glint_light *light = &sh->lights[li];
        int point = light->kind == GLINT_LIGHT_POINT;
        /* a point light relative to the eye, as the positions are */
        glint_vec3 lv = point ? glint__v3_sub(light->v, s->cam.eye) : light->v;
        const vf lx0 = vset((float)lv.x), ly0 = vset((float)lv.y), lz0 = vset((float)lv.z);
        const int phong = sh->geometry == GLINT_GEOMETRY_PHONG;
        /* the cosine each sample's lobe takes, -1 where the light is behind */
        for (size_t k = 0; k < covered; k += STEP) {
            vf nx = vload(&f[F_NX][k]), ny = vload(&f[F_NY][k]), nz = vload(&f[F_NZ][k]);
            vf vx = vload(&f[F_VX][k]), vy = vload(&f[F_VY][k]), vz = vload(&f[F_VZ][k]);
            vf lx = lx0, ly = ly0, lz = lz0;
            if (point) {
                lx = vsub(lx0, vload(&f[F_PX][k]));
                ly = vsub(ly0, vload(&f[F_PY][k]));
                lz = vsub(lz0, vload(&f[F_PZ][k]));
                vnormalize(&lx, &ly, &lz);
            }
            vf nl = vdot(nx, ny, nz, lx, ly, lz);
            vf c;
            if (phong) {
                vf two_nl = vadd(nl, nl);
                c = vdot(vsub(vmul(nx, two_nl), lx), vsub(vmul(ny, two_nl), ly),
                         vsub(vmul(nz, two_nl), lz), vx, vy, vz);
            } else {
                vf hx = vadd(lx, vx), hy = vadd(ly, vy), hz = vadd(lz, vz);
                vnormalize(&hx, &hy, &hz);
                c = vdot(nx, ny, nz, hx, hy, hz);
            }
            vm lit = vgt(nl, zero);
            vstore(&f[F_COS][k], vsel(lit, c, vset(-1.0f)));
            vstore(&f[F_LAMBERT][k], vsel(lit, nl, zero));
        }
        /* The lobe, one batch per group (its own n); one group needs no
         * gathering. */
        if (sh->group_count == 1) {
            sh->model->batch(sh->model, f[F_COS], sh->group_n[0], f[F_LOBE], covered);
            float sc = (float)sh->group_scale[0];
            for (size_t k = 0; k < covered; k++)
                f[F_SCALE][k] = sc;
        } else {
            for (size_t g = 0; g < sh->group_count; g++) {
                size_t m = 0;
                for (size_t k = 0; k < covered; k++)
                    if (b->group[k] == g) {
                        b->gather_idx[m] = (uint32_t)k;
                        b->gather_in[m] = f[F_COS][k];
                        m++;
                    }
                if (!m)
                    continue;
                sh->model->batch(sh->model, b->gather_in, sh->group_n[g], b->gather_out, m);
                float sc = (float)sh->group_scale[g];
                for (size_t q = 0; q < m; q++) {
                    f[F_LOBE][b->gather_idx[q]] = b->gather_out[q];
                    f[F_SCALE][b->gather_idx[q]] = sc;
                }
            }
        }
        for (size_t k = covered; k % VW; k++)
            f[F_LOBE][k] = f[F_SCALE][k] = 0.0f;
        double e = light->intensity;
        const vf kd_r = vset((float)(e * light->color.x * sh->diffuse.x));
        const vf kd_g = vset((float)(e * light->color.y * sh->diffuse.y));
        const vf kd_b = vset((float)(e * light->color.z * sh->diffuse.z));
        const vf ks_r = vset((float)(e * light->color.x * sh->specular.x));
        const vf ks_g = vset((float)(e * light->color.y * sh->specular.y));
        const vf ks_b = vset((float)(e * light->color.z * sh->specular.z));
        for (size_t k = 0; k < covered; k += STEP) {
            vf nl = vload(&f[F_LAMBERT][k]), lobe = vload(&f[F_LOBE][k]);
            vf scaled = vmul(lobe, vload(&f[F_SCALE][k]));
            vstore(&f[F_R][k], vadd(vload(&f[F_R][k]), vadd(vmul(kd_r, nl), vmul(ks_r, scaled))));
            vstore(&f[F_G][k], vadd(vload(&f[F_G][k]), vadd(vmul(kd_g, nl), vmul(ks_g, scaled))));
            vstore(&f[F_B][k], vadd(vload(&f[F_B][k]), vadd(vmul(kd_b, nl), vmul(ks_b, scaled))));
            vstore(&f[F_SPEC][k], vmax(lobe, vload(&f[F_SPEC][k])));
        }
    }
    for (size_t k = 0; k < covered; k++) {
        size_t i = (size_t)b->sample[k];
        b->rgb[3 * i] = f[F_R][k];
        b->rgb[3 * i + 1] = f[F_G][k];
        b->rgb[3 * i + 2] = f[F_B][k];
        b->spec[i] = f[F_SPEC][k];
    }
    return covered;
}
