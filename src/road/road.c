/*
 * road.c -- road surfaces: the analytic roads, the mfmc road file, the evaluation of
 * height, gradient, normal and friction (mfmc/road.h).  The OpenCRG reader and its grid
 * are in crg.c.
 *
 * Every analytic feature has continuous first derivatives: the crown is a circular arc
 * (continued by its tangent beyond 0.99 R, flagged), the sine is smooth, and the edges of
 * the step, the cleat and the ramp are rounded over their transition length -- the step
 * by the cubic S(t) = 3t^2 - 2t^3 (S' = 0 at both ends), the ramp by parabolas, so that
 * its grade is continuous.
 */
#include <errno.h>
#include <stdarg.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "road/road_internal.h"
#include "tir/tir_internal.h"

#define ROAD_PI 3.14159265358979323846

void *mfmc_road__realloc(const mfmc_allocator *a, void *p, size_t osize, size_t nsize)
{
    if (a && a->alloc)
        return a->alloc(a->ud, p, osize, nsize);
    (void)osize;
    if (nsize == 0) {
        free(p);
        return NULL;
    }
    return realloc(p, nsize);
}

/* The message of a failing call into errbuf (errlen bytes, may be NULL); returns st. */
static int say(char *errbuf, size_t errlen, int st, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 4, 5)))
#endif
    ;
static int say(char *errbuf, size_t errlen, int st, const char *fmt, ...)
{
    if (errbuf && errlen) {
        va_list ap;
        va_start(ap, fmt);
        vsnprintf(errbuf, errlen, fmt, ap);
        va_end(ap);
    }
    return st;
}

/* The checks of an analytic description; MFMC_OK or the error with its message. */
static int check_analytic(const mfmc_road_analytic *d, char *errbuf, size_t errlen)
{
    const double *m[] = {&d->z0,     &d->slope,    &d->cross_slope, &d->mu,
                         &d->height, &d->length,   &d->position,    &d->transition,
                         &d->heading};
    const char *names[] = {"z0",     "slope",    "cross_slope", "mu",     "height",
                           "length", "position", "transition",  "heading"};
    size_t i;
    for (i = 0; i < sizeof m / sizeof m[0]; i++)
        if (!isfinite(*m[i]))
            return say(errbuf, errlen, MFMC_EDOMAIN, "road: %s is %g (not finite)", names[i],
                       *m[i]);
    if (d->kind < MFMC_ROAD_PLANE || d->kind > MFMC_ROAD_RAMP)
        return say(errbuf, errlen, MFMC_EINVAL, "road: kind %d is not an mfmc_road_kind",
                   d->kind);
    if (d->mu < 0.0)
        return say(errbuf, errlen, MFMC_EDOMAIN, "road: %s %g is negative", "mu", d->mu);
    if (d->kind != MFMC_ROAD_PLANE && d->kind != MFMC_ROAD_STEP && !(d->length > 0.0))
        return say(errbuf, errlen, MFMC_EDOMAIN,
                   "road: %s must be > 0 for this kind (radius, wavelength, width or "
                   "length), not %g", "length", d->length);
    if ((d->kind == MFMC_ROAD_STEP || d->kind == MFMC_ROAD_CLEAT ||
         d->kind == MFMC_ROAD_RAMP) &&
        !(d->transition > 0.0))
        return say(errbuf, errlen, MFMC_EDOMAIN,
                   "road: %s must be > 0 (the rounded edge keeps the normal continuous; a "
                   "sharp edge has none), not %g", "transition", d->transition);
    return MFMC_OK;
}

int mfmc_road_create(const mfmc_road_analytic *desc, const mfmc_allocator *alloc,
                     mfmc_road **out, char *errbuf, size_t errlen)
{
    mfmc_road *r;
    int st;
    if (out)
        *out = NULL;
    if (!desc || !out)
        return say(errbuf, errlen, MFMC_EINVAL, "mfmc_road_create: NULL argument");
    st = check_analytic(desc, errbuf, errlen);
    if (st != MFMC_OK)
        return st;
    r = mfmc_road__realloc(alloc, NULL, 0, sizeof *r);
    if (!r)
        return say(errbuf, errlen, MFMC_ENOMEM, "road: out of memory");
    memset(r, 0, sizeof *r);
    if (alloc)
        r->alloc = *alloc;
    r->type = desc->kind;
    r->a = *desc;
    r->mu = desc->mu > 0.0 ? desc->mu : 1.0;
    *out = r;
    return MFMC_OK;
}

void mfmc_road_free(mfmc_road **road)
{
    mfmc_road *r;
    mfmc_allocator a;
    if (!road || !*road)
        return;
    r = *road;
    if (r->image_at) { /* a road image (image.c): the memory is the caller's */
        *road = NULL;
        return;
    }
    a = r->alloc;
    mfmc_road__grid_free(r);
    mfmc_road__realloc(&a, r, sizeof *r, 0);
    *road = NULL;
}

/* The C1 cubic step S(t) (0 for t <= 0, 1 for t >= 1) and its derivative. */
static double smoothstep(double t, double *ds, double *dds)
{
    if (t <= 0.0 || t >= 1.0) {
        *ds = *dds = 0.0;
        return t <= 0.0 ? 0.0 : 1.0;
    }
    *ds = 6.0 * t * (1.0 - t);
    *dds = 6.0 - 12.0 * t;
    return t * t * (3.0 - 2.0 * t);
}

/* The rounded kink of the ramp: 0 before -L/2, t after +L/2, a parabola between. */
static double rounded_kink(double t, double l, double *dq, double *ddq)
{
    *ddq = 0.0;
    if (t <= -0.5 * l) {
        *dq = 0.0;
        return 0.0;
    }
    if (t >= 0.5 * l) {
        *dq = 1.0;
        return t;
    }
    *ddq = 1.0 / l;
    *dq = (t + 0.5 * l) / l;
    return (t + 0.5 * l) * (t + 0.5 * l) / (2.0 * l);
}

/* The analytic surface: height, gradient and second derivatives h[3] (xx, xy, yy);
 * returns the flags. */
static int analytic_eval(const mfmc_road_analytic *a, double x, double y, double *z,
                         double *zx, double *zy, double h[3])
{
    int flags = 0;
    *z = a->z0 + a->slope * x + a->cross_slope * y;
    *zx = a->slope;
    *zy = a->cross_slope;
    h[0] = h[1] = h[2] = 0.0;
    switch (a->kind) {
    case MFMC_ROAD_CROWN: {
        double rr = a->length, dy = y - a->position, lim = 0.99 * rr, q, f, df;
        double dyc = dy > lim ? lim : (dy < -lim ? -lim : dy);
        q = sqrt(rr * rr - dyc * dyc);
        f = q - rr;
        df = -dyc / q;
        if (dyc != dy) { /* beyond 0.99 R: the tangent continues (C1), flagged */
            f += df * (dy - dyc);
            flags |= MFMC_ROAD_FLAG_OUTSIDE;
        }
        *z += f;
        *zy += df;
        if (dyc == dy)
            h[2] = -rr * rr / (q * q * q);
        break;
    }
    case MFMC_ROAD_SINE: {
        double ch = cos(a->heading), sh = sin(a->heading), k = 2.0 * ROAD_PI / a->length;
        double s = x * ch + y * sh - a->position;
        double dzs = a->height * k * cos(k * s), sn = a->height * sin(k * s);
        *z += sn;
        *zx += dzs * ch;
        *zy += dzs * sh;
        h[0] = -k * k * sn * ch * ch;
        h[1] = -k * k * sn * ch * sh;
        h[2] = -k * k * sn * sh * sh;
        break;
    }
    case MFMC_ROAD_STEP:
    case MFMC_ROAD_CLEAT: {
        double ds, dds, t = (x - a->position) / a->transition + 0.5, l = a->transition;
        double s = smoothstep(t, &ds, &dds);
        *z += a->height * s;
        *zx += a->height * ds / l;
        h[0] = a->height * dds / (l * l);
        if (a->kind == MFMC_ROAD_CLEAT) {
            t = (x - a->position - a->length) / l + 0.5;
            s = smoothstep(t, &ds, &dds);
            *z -= a->height * s;
            *zx -= a->height * ds / l;
            h[0] -= a->height * dds / (l * l);
        }
        break;
    }
    case MFMC_ROAD_RAMP: {
        double g = a->height / a->length, d1, d2, dd1, dd2;
        double q1 = rounded_kink(x - a->position, a->transition, &d1, &dd1);
        double q2 = rounded_kink(x - a->position - a->length, a->transition, &d2, &dd2);
        *z += g * (q1 - q2);
        *zx += g * (d1 - d2);
        h[0] = g * (dd1 - dd2);
        break;
    }
    default:
        break;
    }
    return flags;
}

/* The road point of a height, gradient and Hessian: the upward unit normal, friction. */
static void fill_point(const mfmc_road *road, double z, double zx, double zy,
                       const double h[3], int flags, mfmc_road_point *out)
{
    double inv = 1.0 / sqrt(1.0 + zx * zx + zy * zy);
    out->z = z;
    out->dzdx = zx;
    out->dzdy = zy;
    out->dzdxx = h[0];
    out->dzdxy = h[1];
    out->dzdyy = h[2];
    out->nx = -zx * inv;
    out->ny = -zy * inv;
    out->nz = inv;
    out->mu = road->mu;
    out->flags = flags;
}

int mfmc_road_eval(const mfmc_road *road, double x, double y, mfmc_road_point *out)
{
    double z, zx, zy, h[3];
    int flags;
    if (!road || !out)
        return MFMC_EINVAL;
    if (!isfinite(x) || !isfinite(y))
        return MFMC_EDOMAIN;
    if (road->type == MFMC_ROAD_TYPE_CRG)
        flags = mfmc_road__grid_eval(&road->g, x, y, &z, &zx, &zy, h);
    else
        flags = analytic_eval(&road->a, x, y, &z, &zx, &zy, h);
    fill_point(road, z, zx, zy, h, flags, out);
    return MFMC_OK;
}

int mfmc_road_eval_cached(const mfmc_road *road, double x, double y,
                          mfmc_road_cache *cache, mfmc_road_point *out)
{
    double z, zx, zy, h[3];
    if (!cache)
        return MFMC_EINVAL;
    if (road && out && road->type == MFMC_ROAD_TYPE_CRG && isfinite(x) && isfinite(y) &&
        mfmc_road__grid_cached(&road->g, x, y, cache, &z, &zx, &zy, h) == 0) {
        fill_point(road, z, zx, zy, h, 0, out);
        return MFMC_OK;
    }
    return mfmc_road_eval(road, x, y, out);
}

int mfmc_road_height(const mfmc_road *road, double x, double y, double *z)
{
    double zx, zy, h[3];
    if (!road || !z)
        return MFMC_EINVAL;
    if (!isfinite(x) || !isfinite(y))
        return MFMC_EDOMAIN;
    if (road->type == MFMC_ROAD_TYPE_CRG)
        (void)mfmc_road__grid_eval(&road->g, x, y, z, NULL, NULL, NULL);
    else
        (void)analytic_eval(&road->a, x, y, z, &zx, &zy, h);
    return MFMC_OK;
}

int mfmc_road_height_cached(const mfmc_road *road, double x, double y,
                            const mfmc_road_cache *cache, double *z)
{
    if (!cache)
        return MFMC_EINVAL;
    if (road && z && road->type == MFMC_ROAD_TYPE_CRG && isfinite(x) && isfinite(y) &&
        mfmc_road__grid_height_cached(&road->g, x, y, cache, z) == 0)
        return MFMC_OK;
    return mfmc_road_height(road, x, y, z);
}

double mfmc_road_max_curvature(const mfmc_road *road)
{
    const mfmc_road_analytic *a;
    if (!road)
        return HUGE_VAL;
    if (road->type == MFMC_ROAD_TYPE_CRG)
        return road->g.max_curv;
    a = &road->a;
    switch (a->kind) {
    case MFMC_ROAD_SINE: {
        double k = 2.0 * ROAD_PI / a->length;
        return fabs(a->height) * k * k;
    }
    case MFMC_ROAD_STEP:
    case MFMC_ROAD_CLEAT: /* |H S''| / L^2 with |S''| <= 6 */
        return 6.0 * fabs(a->height) / (a->transition * a->transition);
    case MFMC_ROAD_RAMP:
        return fabs(a->height / a->length) / a->transition;
    default: /* the plane, the crown (curving down) */
        return 0.0;
    }
}

/* The tile (mfmc_road_grid.tile) of grid coordinate f = (w - w0) / dw: its cell
 * floor(f), clamped to the n - 1 cells, halved. */
static size_t tile_of(double f, size_t n)
{
    /* (truncation is floor for f > 0, and no libm call; through a signed long, which
     * converts in one instruction where size_t does not: a grid has far fewer than 2^62
     * nodes) */
    long last = (long)n - 2;
    long k = !(f > 0.0) ? 0 : (f >= (double)last ? last : (long)f);
    return (size_t)k / 2;
}

double mfmc_road_max_height(const mfmc_road *road, double x, double y, double radius)
{
    const mfmc_road_grid *g;
    double uc, vc, pad;
    float hi = -HUGE_VALF;
    size_t p0, p1, q0, q1, p, q;
    if (!road || road->type != MFMC_ROAD_TYPE_CRG || !(radius >= 0.0) || !isfinite(x) ||
        !isfinite(y) || !isfinite(radius))
        return HUGE_VAL;
    g = &road->g;
    if (!g->tile)
        return HUGE_VAL;
    /* the tiles of the cells that u_c +- radius, v_c +- radius reach (the square around the
     * disc), 1e-9 m wider for the rounding of a point's (u, v); outside the grid the border
     * cells, whose heights continue there */
    mfmc_road__straight_uv(g, x, y, &uc, &vc);
    pad = radius + 1e-9;
    p0 = tile_of((uc - pad - g->u0) * g->inv_du, g->nu);
    p1 = tile_of((uc + pad - g->u0) * g->inv_du, g->nu);
    q0 = tile_of((vc - pad - g->v[0]) * g->inv_dv, g->nv);
    q1 = tile_of((vc + pad - g->v[0]) * g->inv_dv, g->nv);
    for (p = p0; p <= p1; p++) {
        const float *t = g->tile + p * (g->nv / 2);
        for (q = q0; q <= q1; q++) /* (the largest float is the largest as a double) */
            hi = t[q] > hi ? t[q] : hi;
    }
    return (double)hi;
}

/* ---- the mfmc road file ----------------------------------------------------------------- */

static char upper(char c) { return (c >= 'a' && c <= 'z') ? (char)(c - 'a' + 'A') : c; }

static int same_word(const char *s, size_t n, const char *w)
{
    size_t i;
    for (i = 0; i < n; i++)
        if (w[i] == '\0' || upper(s[i]) != upper(w[i]))
            return 0;
    return w[n] == '\0';
}

/* Read the whole file into a NUL-terminated buffer (freed by the caller). */
static char *slurp(const mfmc_allocator *a, const char *path, size_t *len, size_t *used,
                   char *errbuf, size_t errlen, int *st)
{
    FILE *f = fopen(path, "rb");
    char *buf = NULL;
    size_t cap = 0, n = 0;
    if (!f) {
        *st = MFMC_EIO;
        if (errbuf && errlen)
            snprintf(errbuf, errlen, "%s: cannot open: %s", path, strerror(errno));
        return NULL;
    }
    for (;;) {
        size_t got;
        if (n + 4096 + 1 > cap) {
            size_t ncap = cap ? 2 * cap : 65536;
            char *nb = mfmc_road__realloc(a, buf, cap, ncap);
            if (!nb) {
                mfmc_road__realloc(a, buf, cap, 0);
                fclose(f);
                *st = MFMC_ENOMEM;
                if (errbuf && errlen)
                    snprintf(errbuf, errlen, "%s: out of memory", path);
                return NULL;
            }
            buf = nb;
            cap = ncap;
        }
        got = fread(buf + n, 1, cap - n - 1, f);
        n += got;
        if (got == 0)
            break;
    }
    if (ferror(f)) {
        fclose(f);
        mfmc_road__realloc(a, buf, cap, 0);
        *st = MFMC_EIO;
        if (errbuf && errlen)
            snprintf(errbuf, errlen, "%s: read error", path);
        return NULL;
    }
    fclose(f);
    buf[n] = '\0';
    *len = cap; /* the allocation's size, for freeing */
    *used = n;
    *st = MFMC_OK;
    return buf;
}

/* Whether the text (its first 64 kB) holds an OpenCRG block. */
static int looks_like_crg(const char *buf)
{
    const char *p = buf;
    size_t k = 0;
    while (*p && k < 65536) {
        if ((p == buf || p[-1] == '\n') && p[0] == '$' &&
            (same_word(p, 9, "$ROAD_CRG") || same_word(p, 13, "$KD_DEFINITIO") ||
             same_word(p, 4, "$CT ") || same_word(p, 4, "$CT\n") || same_word(p, 4, "$CT\r")))
            return 1;
        p++;
        k++;
    }
    return 0;
}

#define KEY_MAX 32

/* One "KEY = value" line of the road file: key and value spans (quotes removed). */
static int split_line(const char *s, size_t n, const char **k, size_t *kn, const char **v,
                      size_t *vn)
{
    size_t i = 0, e;
    while (i < n && (s[i] == ' ' || s[i] == '\t'))
        i++;
    *k = s + i;
    while (i < n && s[i] != '=' && s[i] != ' ' && s[i] != '\t')
        i++;
    *kn = (size_t)(s + i - *k);
    while (i < n && (s[i] == ' ' || s[i] == '\t'))
        i++;
    if (i >= n || s[i] != '=' || *kn == 0)
        return 0;
    i++;
    while (i < n && (s[i] == ' ' || s[i] == '\t'))
        i++;
    e = n;
    while (e > i && (s[e - 1] == ' ' || s[e - 1] == '\t' || s[e - 1] == '\r'))
        e--;
    if (e > i + 1 && s[i] == '\'' && s[e - 1] == '\'') {
        i++;
        e--;
    }
    *v = s + i;
    *vn = e - i;
    return 1;
}

static int parse_road_file(mfmc_road **out, const char *path, const char *buf, int interp,
                           const mfmc_allocator *alloc, char *errbuf, size_t errlen)
{
    static const char *const kinds[] = {"", "PLANE", "CROWN", "SINE", "STEP", "CLEAT", "RAMP"};
    mfmc_road_analytic d;
    double *fields[] = {&d.z0,     &d.slope,    &d.cross_slope, &d.mu,     &d.height,
                        &d.length, &d.position, &d.transition,  &d.heading};
    const char *names[] = {"Z0",     "SLOPE",    "CROSS_SLOPE", "MU",     "HEIGHT",
                           "LENGTH", "POSITION", "TRANSITION",  "HEADING"};
    char crg[1024] = "";
    const char *p = buf;
    int line = 0, in_road = 0, seen_road = 0, is_crg = 0, st;
    memset(&d, 0, sizeof d);
    while (*p) {
        const char *e = strchr(p, '\n'), *k, *v;
        size_t n = e ? (size_t)(e - p) : strlen(p), kn, vn, i, c = 0;
        line++;
        /* comments: '!' anywhere, '$' at the start */
        while (c < n && p[c] != '!')
            c++;
        n = c;
        while (n && (p[n - 1] == ' ' || p[n - 1] == '\t' || p[n - 1] == '\r'))
            n--;
        {
            size_t b = 0;
            while (b < n && (p[b] == ' ' || p[b] == '\t'))
                b++;
            if (b == n || p[b] == '$') {
                p = e ? e + 1 : p + strlen(p);
                continue;
            }
            if (p[b] == '[') {
                in_road = same_word(p + b, n - b, "[ROAD]");
                seen_road |= in_road;
                p = e ? e + 1 : p + strlen(p);
                continue;
            }
        }
        if (!in_road) {
            p = e ? e + 1 : p + strlen(p);
            continue;
        }
        if (!split_line(p, n, &k, &kn, &v, &vn)) {
            if (errbuf && errlen)
                snprintf(errbuf, errlen, "%s:%d: expected KEY = value", path, line);
            return MFMC_EPARSE;
        }
        if (same_word(k, kn, "TYPE")) {
            int found = 0;
            for (i = 1; i < sizeof kinds / sizeof kinds[0]; i++)
                if (same_word(v, vn, kinds[i])) {
                    d.kind = (int)i;
                    found = 1;
                }
            if (same_word(v, vn, "CRG")) {
                is_crg = 1;
                found = 1;
            }
            if (!found) {
                if (errbuf && errlen)
                    snprintf(errbuf, errlen, "%s:%d: TYPE '%.*s': expected plane, crown, "
                             "sine, step, cleat, ramp or crg", path, line, (int)vn, v);
                return MFMC_EPARSE;
            }
        } else if (same_word(k, kn, "CRG_FILE")) {
            if (vn + 1 > sizeof crg) {
                if (errbuf && errlen)
                    snprintf(errbuf, errlen, "%s:%d: CRG_FILE is too long", path, line);
                return MFMC_EPARSE;
            }
            memcpy(crg, v, vn);
            crg[vn] = '\0';
        } else if (same_word(k, kn, "INTERP")) {
            if (same_word(v, vn, "SMOOTH"))
                interp = MFMC_ROAD_SMOOTH;
            else if (same_word(v, vn, "BILINEAR"))
                interp = MFMC_ROAD_BILINEAR;
            else {
                if (errbuf && errlen)
                    snprintf(errbuf, errlen, "%s:%d: INTERP '%.*s': expected smooth or "
                             "bilinear", path, line, (int)vn, v);
                return MFMC_EPARSE;
            }
        } else {
            int found = 0;
            for (i = 0; i < sizeof fields / sizeof fields[0]; i++)
                if (same_word(k, kn, names[i])) {
                    found = 1;
                    if (mfmc_tir_parse_number(v, vn, fields[i]) != 0) {
                        if (errbuf && errlen)
                            snprintf(errbuf, errlen, "%s:%d: %s: '%.*s' is not a finite "
                                     "number", path, line, names[i], (int)vn, v);
                        return MFMC_EPARSE;
                    }
                }
            if (!found) {
                if (errbuf && errlen)
                    snprintf(errbuf, errlen, "%s:%d: unknown key '%.*s'", path, line,
                             (int)kn, k);
                return MFMC_EPARSE;
            }
        }
        p = e ? e + 1 : p + strlen(p);
    }
    if (!seen_road) {
        if (errbuf && errlen)
            snprintf(errbuf, errlen, "%s: neither an OpenCRG file nor an mfmc road file "
                     "(no [ROAD] section)", path);
        return MFMC_EPARSE;
    }
    if (is_crg) {
        char full[2048];
        const char *slash = strrchr(path, '/');
        mfmc_road *r;
        if (!crg[0]) {
            if (errbuf && errlen)
                snprintf(errbuf, errlen, "%s: TYPE = 'crg' needs CRG_FILE", path);
            return MFMC_EPARSE;
        }
        if (crg[0] != '/' && slash)
            snprintf(full, sizeof full, "%.*s/%s", (int)(slash - path), path, crg);
        else
            snprintf(full, sizeof full, "%s", crg);
        if (!(d.mu >= 0.0)) {
            if (errbuf && errlen)
                snprintf(errbuf, errlen, "%s: MU %g is negative", path, d.mu);
            return MFMC_EPARSE;
        }
        st = mfmc_road_open(full, interp, alloc, &r, errbuf, errlen);
        if (st == MFMC_OK || st == MFMC_WARNING) {
            if (d.mu > 0.0)
                r->mu = d.mu;
            *out = r;
        }
        return st;
    }
    if (d.kind == 0) {
        if (errbuf && errlen)
            snprintf(errbuf, errlen, "%s: [ROAD] has no TYPE", path);
        return MFMC_EPARSE;
    }
    st = mfmc_road_create(&d, alloc, out, errbuf, errlen);
    if (st != MFMC_OK && errbuf && errlen) {
        char tmp[256];
        snprintf(tmp, sizeof tmp, "%s", errbuf);
        snprintf(errbuf, errlen, "%s: %s", path, tmp);
    }
    return st;
}

int mfmc_road_open(const char *path, int interp, const mfmc_allocator *alloc,
                   mfmc_road **out, char *errbuf, size_t errlen)
{
    char *buf;
    size_t cap = 0, used = 0;
    int st;
    if (out)
        *out = NULL;
    if (!path || !out)
        return say(errbuf, errlen, MFMC_EINVAL, "mfmc_road_open: NULL argument");
    if (interp != MFMC_ROAD_SMOOTH && interp != MFMC_ROAD_BILINEAR)
        return say(errbuf, errlen, MFMC_EINVAL,
                   "mfmc_road_open: interp %d is not an mfmc_road_interp", interp);
    buf = slurp(alloc, path, &cap, &used, errbuf, errlen, &st);
    if (!buf)
        return st;
    if (looks_like_crg(buf)) {
        mfmc_road *r = mfmc_road__realloc(alloc, NULL, 0, sizeof *r);
        if (!r) {
            mfmc_road__realloc(alloc, buf, cap, 0);
            return say(errbuf, errlen, MFMC_ENOMEM, "%s: out of memory", path);
        }
        memset(r, 0, sizeof *r);
        if (alloc)
            r->alloc = *alloc;
        r->type = MFMC_ROAD_TYPE_CRG;
        r->mu = 1.0;
        st = mfmc_road__read_crg(r, path, buf, used, interp, errbuf, errlen);
        mfmc_road__realloc(alloc, buf, cap, 0);
        if (st != MFMC_OK && st != MFMC_WARNING) {
            mfmc_road_free(&r);
            return st;
        }
        *out = r;
        return st;
    }
    st = parse_road_file(out, path, buf, interp, alloc, errbuf, errlen);
    mfmc_road__realloc(alloc, buf, cap, 0);
    return st;
}
