/*
 * crg.c -- ASAM OpenCRG road files: the reader and the grid's evaluation.
 *
 * The format, as the OpenCRG user guide and the sample files of the OpenCRG project
 * describe it (asam-ev/OpenCRG, crg-txt/ and crg-bin/; written here from that description):
 *   - a clear-text header of blocks, each opened by a line starting with '$': $CT (comment
 *     text), $ROAD_CRG (KEY = value lines: REFERENCE_LINE_START_U / _END_U / _INCREMENT,
 *     _START_X / _Y / _PHI / _Z, _START_S (slope) / _START_B (banking),
 *     LONG_SECTION_V_RIGHT / _LEFT / _INCREMENT), $ROAD_CRG_OPTS, $ROAD_CRG_MODS,
 *     $ROAD_CRG_FILE, $KD_Definition (the data format "#:LRFI" and the channels, one
 *     "D:name,unit" line each; "U:" is a virtual channel, not in the data).  '*' in column
 *     1 and '!' in a line start comments; "$!" lines are rulers.
 *   - a line starting with "$$$$" ends the header; the data follow as rows of the channels
 *     in their D: order, one row per reference-line point u_i = START_U + i INCREMENT:
 *     LRFI / LDFI: text, each row starting a new line of 80 columns holding 8 fields of 10
 *     characters (LRFI) or 4 of 20 (LDFI), a row wrapping onto further lines; a field
 *     starting with '*' is a missing value.  KRBI / KDBI: big-endian IEEE floats (4
 *     bytes) or doubles (8 bytes), the rows one after another; NaN is a missing value.
 *   - channels: long sections (heights at v, given by LONG_SECTION_V_* or by "at v = ..."
 *     in their names), "reference line phi" (heading of the segment ending at point i, row
 *     0 unused), "... slope" (dz/du of the reference line on that segment, row 0 unused),
 *     "... banking" (cross slope, z += banking v, v clipped to the grid).
 *   - road height z(u, v) = grid(u, v) + reference-line z(u) + banking(u) v; the reference
 *     line starts at (START_X, START_Y, START_Z) and its points follow by Euler steps of
 *     INCREMENT along the headings (OpenCRG's forward integration).
 *   - missing heights in a cross-section take the value of the nearest valid one towards
 *     the right (lower v), those at the right edge the first valid one (OpenCRG's default
 *     "keep last"); every replacement is reported.
 * Not supported, with an error: $ROAD_CRG_FILE references and reference-line x / y
 * channels.  Not applied, with a warning: non-empty $ROAD_CRG_OPTS / $ROAD_CRG_MODS
 * (OpenCRG's defaults are used) and header keys that do not define the grid.
 *
 * Evaluation: a curved reference line is the polyline of its points; a point belongs to
 * the nearest segment (exact for a straight line; across a bend u is continuous only to
 * O(v dphi)).  Bilinear: OpenCRG's evaluation.  Smooth: in each direction the cubic
 * Hermite interpolant with node slopes from the three-point (quadratic) difference
 * (one-sided at the edges), tensor product: C1 with continuous normals, through the same
 * grid values; the reference-line height and the banking use the same u weights.  The
 * cached evaluation (mfmc_road_eval_cached) writes the same smooth surface of one interior
 * cell as polynomials in the cell coordinates (the Catmull-Rom form of those weights) and
 * keeps them in the caller's cache, keyed by a digest of the grid's values; tiles of 2 x 2
 * cells hold upper bounds of the height (mfmc_road_max_height).
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "road/road_internal.h"
#include "tir/tir_internal.h"

#define MAX_CHANNELS 4096
#define MAX_GRID ((size_t)1 << 30)

enum { CH_Z = 0, CH_PHI, CH_SLOPE, CH_BANK };

static unsigned long long grid_digest(const mfmc_road_grid *g);
static void segment_boxes(mfmc_road_grid *g, float *mem, size_t mem_floats);

typedef struct crg_header {
    double start_u, end_u, inc, start_x, start_y, start_phi, start_z, start_s, start_b;
    double v_right, v_left, v_inc;
    int has_start_u, has_end_u, has_inc, has_v_right, has_v_left, has_v_inc;
    int format; /* 0 none, 1 LRFI, 2 LDFI, 3 KRBI, 4 KDBI */
    int format_line;
    size_t nch;        /* data channels */
    int *kind;         /* CH_* per channel */
    double *vpos;      /* v of a long section from its name, NAN if none */
    int *line;         /* definition line of each channel */
    size_t nz;
    int ignored_keys, ignored_first_line, opts_lines, opts_first_line;
    char ignored_first[48];
} crg_header;

static char low(char c) { return (c >= 'A' && c <= 'Z') ? (char)(c - 'A' + 'a') : c; }

/* Case-insensitive: does s[0..n) start with w? */
static int starts(const char *s, size_t n, const char *w)
{
    size_t i;
    for (i = 0; w[i]; i++)
        if (i >= n || low(s[i]) != low(w[i]))
            return 0;
    return 1;
}

/* Case-insensitive search of w in s[0..n); the offset after it, or 0. */
static size_t find(const char *s, size_t n, const char *w)
{
    size_t i, m = strlen(w);
    for (i = 0; i + m <= n; i++)
        if (starts(s + i, n - i, w))
            return i + m;
    return 0;
}

static void trim(const char **s, size_t *n)
{
    while (*n && (**s == ' ' || **s == '\t')) {
        (*s)++;
        (*n)--;
    }
    while (*n && ((*s)[*n - 1] == ' ' || (*s)[*n - 1] == '\t' || (*s)[*n - 1] == '\r'))
        (*n)--;
}

static int fail(char *errbuf, size_t errlen, int st, const char *path, int line,
                const char *msg)
{
    if (errbuf && errlen) {
        if (line > 0)
            snprintf(errbuf, errlen, "%s:%d: %s", path, line, msg);
        else
            snprintf(errbuf, errlen, "%s: %s", path, msg);
    }
    return st;
}

/* One KEY = value line of $ROAD_CRG. */
static int header_key(crg_header *h, const char *path, int line, const char *s, size_t n,
                      char *errbuf, size_t errlen)
{
    static const char *const keys[] = {
        "reference_line_start_u",   "reference_line_end_u",    "reference_line_increment",
        "reference_line_start_x",   "reference_line_start_y",  "reference_line_start_phi",
        "reference_line_start_z",   "reference_line_start_s",  "reference_line_start_b",
        "long_section_v_right",     "long_section_v_left",     "long_section_v_increment"};
    double *dst[] = {&h->start_u, &h->end_u,   &h->inc,     &h->start_x,
                     &h->start_y, &h->start_phi, &h->start_z, &h->start_s,
                     &h->start_b, &h->v_right, &h->v_left,  &h->v_inc};
    int *has[] = {&h->has_start_u, &h->has_end_u, &h->has_inc, NULL, NULL, NULL,
                  NULL,           NULL,          NULL,         &h->has_v_right,
                  &h->has_v_left, &h->has_v_inc};
    const char *eq = memchr(s, '=', n), *k = s, *v;
    size_t kn, vn, i;
    char msg[160];
    if (!eq)
        return fail(errbuf, errlen, MFMC_EPARSE, path, line, "$ROAD_CRG: expected KEY = value");
    kn = (size_t)(eq - s);
    v = eq + 1;
    vn = n - kn - 1;
    trim(&k, &kn);
    trim(&v, &vn);
    for (i = 0; i < sizeof keys / sizeof keys[0]; i++) {
        if (kn == strlen(keys[i]) && starts(k, kn, keys[i])) {
            if (mfmc_tir_parse_number(v, vn, dst[i]) != 0) {
                snprintf(msg, sizeof msg, "%.*s: '%.*s' is not a finite number", (int)kn, k,
                         (int)(vn > 40 ? 40 : vn), v);
                return fail(errbuf, errlen, MFMC_EPARSE, path, line, msg);
            }
            if (has[i])
                *has[i] = 1;
            return MFMC_OK;
        }
    }
    /* end values, geodetic positions, ...: not needed for the grid -- reported */
    if (h->ignored_keys++ == 0) {
        snprintf(h->ignored_first, sizeof h->ignored_first, "%.*s", (int)(kn > 40 ? 40 : kn),
                 k);
        h->ignored_first_line = line;
    }
    return MFMC_OK;
}

/* One D: line of $KD_Definition. */
static int channel_def(const mfmc_allocator *a, crg_header *h, const char *path, int line,
                       const char *s, size_t n, char *errbuf, size_t errlen)
{
    int kind;
    double vpos = NAN;
    size_t at;
    if (h->nch >= MAX_CHANNELS)
        return fail(errbuf, errlen, MFMC_EPARSE, path, line, "more than 4096 data channels");
    if (find(s, n, "long section")) {
        kind = CH_Z;
        at = find(s, n, "at v");
        if (at) {
            const char *p = s + at, *e;
            size_t m = n - at;
            trim(&p, &m);
            if (m && *p == '=') {
                p++;
                m--;
            }
            trim(&p, &m);
            e = p;
            while ((size_t)(e - p) < m && *e != ',' && *e != ' ')
                e++;
            if (mfmc_tir_parse_number(p, (size_t)(e - p), &vpos) != 0)
                return fail(errbuf, errlen, MFMC_EPARSE, path, line,
                            "long section: the number after 'at v =' is not readable");
        }
    } else if (find(s, n, "phi")) {
        kind = CH_PHI;
    } else if (find(s, n, "slope")) {
        kind = CH_SLOPE;
    } else if (find(s, n, "banking")) {
        kind = CH_BANK;
    } else if (find(s, n, "reference line x") || find(s, n, "reference line y")) {
        return fail(errbuf, errlen, MFMC_EUNSUPPORTED, path, line,
                    "reference-line x / y channels are not supported (give phi)");
    } else {
        return fail(errbuf, errlen, MFMC_EPARSE, path, line,
                    "unknown data channel (expected long section, reference line phi, "
                    "slope or banking)");
    }
    if ((h->nch & 63) == 0) {
        size_t o = h->nch, nn = h->nch + 64;
        int *k2 = mfmc_road__realloc(a, h->kind, o * sizeof *k2, nn * sizeof *k2);
        double *v2;
        int *l2;
        if (!k2)
            return fail(errbuf, errlen, MFMC_ENOMEM, path, line, "out of memory");
        h->kind = k2;
        v2 = mfmc_road__realloc(a, h->vpos, o * sizeof *v2, nn * sizeof *v2);
        if (!v2)
            return fail(errbuf, errlen, MFMC_ENOMEM, path, line, "out of memory");
        h->vpos = v2;
        l2 = mfmc_road__realloc(a, h->line, o * sizeof *l2, nn * sizeof *l2);
        if (!l2)
            return fail(errbuf, errlen, MFMC_ENOMEM, path, line, "out of memory");
        h->line = l2;
    }
    if (kind != CH_Z) {
        size_t i;
        for (i = 0; i < h->nch; i++)
            if (h->kind[i] == kind)
                return fail(errbuf, errlen, MFMC_EPARSE, path, line,
                            "this reference-line channel is defined twice");
    }
    h->kind[h->nch] = kind;
    h->vpos[h->nch] = vpos;
    h->line[h->nch] = line;
    h->nch++;
    if (kind == CH_Z)
        h->nz++;
    return MFMC_OK;
}

static void header_free(const mfmc_allocator *a, crg_header *h)
{
    size_t cap = (h->nch + 63) / 64 * 64;
    mfmc_road__realloc(a, h->kind, cap * sizeof *h->kind, 0);
    mfmc_road__realloc(a, h->vpos, cap * sizeof *h->vpos, 0);
    mfmc_road__realloc(a, h->line, cap * sizeof *h->line, 0);
}

/* Read the header; *data is the offset of the first data byte, *data_line its line. */
static int read_header(const mfmc_allocator *a, crg_header *h, const char *path,
                       const char *buf, size_t len, size_t *data, int *data_line,
                       char *errbuf, size_t errlen)
{
    enum { B_NONE, B_CT, B_ROAD, B_OPTS, B_KD, B_OTHER } block = B_NONE;
    size_t pos = 0;
    int line = 0, st;
    while (pos < len) {
        const char *s = buf + pos, *nl = memchr(s, '\n', len - pos);
        size_t n = nl ? (size_t)(nl - s) : len - pos, c;
        line++;
        pos += n + (nl ? 1 : 0);
        if (n >= 4 && memcmp(s, "$$$$", 4) == 0) {
            *data = pos;
            *data_line = line + 1;
            return MFMC_OK;
        }
        if (memchr(s, '\0', n))
            return fail(errbuf, errlen, MFMC_EPARSE, path, line,
                        "binary data before the $$$$ line that ends the header");
        if (n && s[0] == '$') {
            if (n >= 2 && s[1] == '!')
                continue; /* ruler */
            if (starts(s, n, "$ROAD_CRG_OPTS") || starts(s, n, "$ROAD_CRG_MODS"))
                block = B_OPTS;
            else if (starts(s, n, "$ROAD_CRG_FILE"))
                return fail(errbuf, errlen, MFMC_EUNSUPPORTED, path, line,
                            "$ROAD_CRG_FILE (a reference to another CRG file) is not "
                            "supported: open the referenced file");
            else if (starts(s, n, "$ROAD_CRG") &&
                     (n == 9 || s[9] == ' ' || s[9] == '\t' || s[9] == '!' || s[9] == '\r'))
                block = B_ROAD;
            else if (starts(s, n, "$KD_DEFINITION"))
                block = B_KD;
            else if (starts(s, n, "$CT"))
                block = B_CT;
            else if (n == 1 || s[1] == ' ' || s[1] == '\r')
                block = B_NONE; /* "$" ends a block */
            else
                block = B_OTHER;
            continue;
        }
        if (block == B_CT || block == B_NONE || block == B_OTHER)
            continue;
        if (n && s[0] == '*')
            continue;
        for (c = 0; c < n && s[c] != '!'; c++) {
        }
        n = c;
        trim(&s, &n);
        if (n == 0)
            continue;
        if (block == B_OPTS) {
            if (h->opts_lines++ == 0)
                h->opts_first_line = line;
            continue;
        }
        if (block == B_ROAD) {
            st = header_key(h, path, line, s, n, errbuf, errlen);
            if (st != MFMC_OK)
                return st;
            continue;
        }
        /* $KD_Definition */
        if (starts(s, n, "#:")) {
            static const char *const fmts[] = {"LRFI", "LDFI", "KRBI", "KDBI"};
            const char *f = s + 2;
            size_t fn = n - 2, i;
            trim(&f, &fn);
            h->format = 0;
            for (i = 0; i < 4; i++)
                if (fn >= 4 && starts(f, fn, fmts[i]))
                    h->format = (int)i + 1;
            if (!h->format)
                return fail(errbuf, errlen, MFMC_EPARSE, path, line,
                            "unknown data format (expected #:LRFI, LDFI, KRBI or KDBI)");
            h->format_line = line;
        } else if (starts(s, n, "D:")) {
            st = channel_def(a, h, path, line, s + 2, n - 2, errbuf, errlen);
            if (st != MFMC_OK)
                return st;
        } else if (!starts(s, n, "U:")) {
            return fail(errbuf, errlen, MFMC_EPARSE, path, line,
                        "$KD_Definition: expected #:FORMAT, U: or D: lines");
        }
    }
    return fail(errbuf, errlen, MFMC_EPARSE, path, line,
                "no $$$$ line: the header never ends, no data");
}

/* Big-endian IEEE value at p. */
static double be_value(const unsigned char *p, int dbl)
{
    if (dbl) {
        unsigned long long u = 0;
        double d;
        int i;
        for (i = 0; i < 8; i++)
            u = (u << 8) | p[i];
        memcpy(&d, &u, sizeof d);
        return d;
    } else {
        unsigned long u = 0;
        unsigned int w;
        float f;
        int i;
        for (i = 0; i < 4; i++)
            u = (u << 8) | p[i];
        w = (unsigned int)u;
        memcpy(&f, &w, sizeof f);
        return (double)f;
    }
}

/* Count the text rows of the data (non-blank lines / lines per row). */
static size_t text_rows(const char *buf, size_t len, size_t pos, size_t lines_per_row)
{
    size_t lines = 0;
    while (pos < len) {
        const char *s = buf + pos, *nl = memchr(s, '\n', len - pos);
        size_t n = nl ? (size_t)(nl - s) : len - pos, k;
        int blank = 1;
        for (k = 0; k < n; k++)
            if (s[k] != ' ' && s[k] != '\t' && s[k] != '\r')
                blank = 0;
        if (!blank)
            lines++;
        pos += n + (nl ? 1 : 0);
    }
    return lines / lines_per_row;
}

int mfmc_road__read_crg(mfmc_road *r, const char *path, const char *buf, size_t len,
                        int interp, char *errbuf, size_t errlen)
{
    const mfmc_allocator *a = &r->alloc;
    mfmc_road_grid *g = &r->g;
    crg_header h;
    size_t data = 0, nu, nv, i, j, nd, per_line, width, lines_per_row, pos, nan_fill = 0;
    size_t total;
    int data_line = 0, st, binary, first_nan_line = 0, first_nan_row = -1;
    double *row = NULL, *dp;
    char msg[256];
    int warn = 0;

    memset(&h, 0, sizeof h);
    h.start_z = 0.0;
    st = read_header(a, &h, path, buf, len, &data, &data_line, errbuf, errlen);
    if (st != MFMC_OK)
        goto out;
    st = MFMC_EPARSE;
    if (!h.format) {
        fail(errbuf, errlen, st, path, 0, "no data format (#:LRFI, LDFI, KRBI or KDBI in "
             "$KD_Definition)");
        goto out;
    }
    if (h.nz < 2) {
        fail(errbuf, errlen, st, path, 0, "fewer than two long sections (D: lines)");
        goto out;
    }
    if (!h.has_inc || !(h.inc > 0.0)) {
        fail(errbuf, errlen, st, path, 0, "REFERENCE_LINE_INCREMENT missing or not > 0");
        goto out;
    }
    binary = h.format >= 3;
    nv = h.nz;
    /* the v axis */
    if (h.has_v_inc) {
        double cnt;
        if (!h.has_v_right || !h.has_v_left || !(h.v_inc > 0.0) || !(h.v_left > h.v_right)) {
            fail(errbuf, errlen, st, path, 0, "LONG_SECTION_V_INCREMENT needs "
                 "LONG_SECTION_V_RIGHT < LONG_SECTION_V_LEFT and an increment > 0");
            goto out;
        }
        cnt = (h.v_left - h.v_right) / h.v_inc + 1.0;
        if (fabs(cnt - floor(cnt + 0.5)) > 1e-6 || (size_t)floor(cnt + 0.5) != nv) {
            snprintf(msg, sizeof msg, "LONG_SECTION_V_RIGHT/LEFT/INCREMENT give %.6g long "
                     "sections, the D: lines %zu", cnt, nv);
            fail(errbuf, errlen, st, path, 0, msg);
            goto out;
        }
    } else {
        size_t k = 0;
        double prev = -HUGE_VAL;
        for (i = 0; i < h.nch; i++) {
            if (h.kind[i] != CH_Z)
                continue;
            if (!isfinite(h.vpos[i])) {
                fail(errbuf, errlen, st, path, h.line[i], "long section without 'at v = "
                     "...' and no LONG_SECTION_V_INCREMENT");
                goto out;
            }
            if (!(h.vpos[i] > prev)) {
                fail(errbuf, errlen, st, path, h.line[i], "long sections must be in "
                     "ascending v (right to left)");
                goto out;
            }
            prev = h.vpos[i];
            k++;
        }
        (void)k;
    }
    /* the u axis */
    if (!h.has_start_u)
        h.start_u = 0.0;
    width = h.format == 1 ? 10 : 20;
    per_line = 80 / width;
    lines_per_row = (h.nch + per_line - 1) / per_line;
    if (h.has_end_u) {
        double cnt = (h.end_u - h.start_u) / h.inc + 1.0;
        if (!(cnt >= 2.0) || fabs(cnt - floor(cnt + 0.5)) > 1e-6 * cnt) {
            snprintf(msg, sizeof msg, "REFERENCE_LINE_END_U - START_U = %.9g is not a "
                     "multiple (>= 1) of the increment %.9g", h.end_u - h.start_u, h.inc);
            fail(errbuf, errlen, st, path, 0, msg);
            goto out;
        }
        nu = (size_t)floor(cnt + 0.5);
    } else if (binary) {
        fail(errbuf, errlen, st, path, 0, "binary data need REFERENCE_LINE_END_U (the "
             "number of rows)");
        goto out;
    } else {
        nu = text_rows(buf, len, data, lines_per_row);
    }
    if (nu < 2) {
        fail(errbuf, errlen, st, path, data_line, "fewer than two data rows");
        goto out;
    }
    if (nu > MAX_GRID / nv) {
        fail(errbuf, errlen, st, path, 0, "grid too large (more than 2^30 values)");
        goto out;
    }
    /* storage: doubles u, refz, bank, px, py, cphi, sphi (nu each), v (nv); floats z, then
     * the tile bounds (mfmc_road_max_height: (nu / 2) (nv / 2) floats, 1/4 of z) */
    nd = 7 * nu + nv;
    total = nd * sizeof(double) + (nu * nv + (nu / 2) * (nv / 2)) * sizeof(float);
    r->block = mfmc_road__realloc(a, NULL, 0, total);
    row = mfmc_road__realloc(a, NULL, 0, h.nch * sizeof *row);
    if (!r->block || !row) {
        st = fail(errbuf, errlen, MFMC_ENOMEM, path, 0, "out of memory for the grid");
        goto out;
    }
    r->block_size = total;
    dp = r->block;
    g->u = dp;
    g->refz = dp + nu;
    g->bank = dp + 2 * nu;
    g->px = dp + 3 * nu;
    g->py = dp + 4 * nu;
    g->cphi = dp + 5 * nu;
    g->sphi = dp + 6 * nu;
    g->v = dp + 7 * nu;
    g->z = (float *)(dp + nd);
    g->tile = g->z + nu * nv;
    g->nu = nu;
    g->nv = nv;
    g->u0 = h.start_u;
    g->du = h.inc;
    g->interp = interp;
    for (i = 0; i < nu; i++)
        g->u[i] = h.start_u + (double)i * h.inc;
    if (h.has_v_inc) {
        for (j = 0; j < nv; j++)
            g->v[j] = h.v_right + (double)j * h.v_inc;
        g->v[nv - 1] = h.v_left;
    } else {
        for (i = 0, j = 0; i < h.nch; i++)
            if (h.kind[i] == CH_Z)
                g->v[j++] = h.vpos[i];
    }
    g->dv = (g->v[nv - 1] - g->v[0]) / (double)(nv - 1);
    g->inv_du = 1.0 / g->du;
    g->inv_dv = 1.0 / g->dv;
    g->v_uniform = 1;
    for (j = 0; j < nv; j++)
        if (fabs(g->v[j] - (g->v[0] + (double)j * g->dv)) > 1e-9 * (1.0 + fabs(g->v[j])))
            g->v_uniform = 0;

    /* the data rows */
    pos = data;
    {
        int line = data_line, have_phi = 0, have_slope = 0, have_bank = 0;
        size_t vals = binary ? (h.format == 3 ? 4 : 8) : 0;
        if (binary && (len - data) / vals / h.nch < nu) {
            snprintf(msg, sizeof msg, "binary data end after %zu of %zu values (%zu rows of "
                     "%zu channels)", (len - data) / vals, nu * h.nch, nu, h.nch);
            fail(errbuf, errlen, st, path, 0, msg);
            goto out;
        }
        for (i = 0; i < nu; i++) {
            int row_line = line;
            if (binary) {
                for (j = 0; j < h.nch; j++) {
                    row[j] = be_value((const unsigned char *)buf + pos, h.format == 4);
                    pos += vals;
                }
            } else {
                size_t got = 0, l;
                for (l = 0; l < lines_per_row; l++) {
                    const char *s, *nl;
                    size_t n, f;
                    /* skip blank lines */
                    for (;;) {
                        size_t k;
                        int blank = 1;
                        if (pos >= len) {
                            snprintf(msg, sizeof msg, "the data end after %zu of %zu rows",
                                     i, nu);
                            fail(errbuf, errlen, st, path, line, msg);
                            goto out;
                        }
                        s = buf + pos;
                        nl = memchr(s, '\n', len - pos);
                        n = nl ? (size_t)(nl - s) : len - pos;
                        for (k = 0; k < n; k++)
                            if (s[k] != ' ' && s[k] != '\t' && s[k] != '\r')
                                blank = 0;
                        if (!blank)
                            break;
                        pos += n + (nl ? 1 : 0);
                        line++;
                    }
                    if (l == 0)
                        row_line = line;
                    while (n && (s[n - 1] == '\r'))
                        n--;
                    for (f = 0; f < per_line && got < h.nch; f++) {
                        const char *fs = s + f * width;
                        size_t fn;
                        if (f * width >= n) {
                            snprintf(msg, sizeof msg, "row %zu has %zu values, the "
                                     "$KD_Definition %zu channels", i + 1, got, h.nch);
                            fail(errbuf, errlen, st, path, line, msg);
                            goto out;
                        }
                        fn = n - f * width < width ? n - f * width : width;
                        trim(&fs, &fn);
                        if (fn && fs[0] == '*')
                            row[got] = NAN;
                        else if (mfmc_tir_parse_number(fs, fn, &row[got]) != 0) {
                            snprintf(msg, sizeof msg, "column %zu: '%.*s' is not a number",
                                     f * width + 1, (int)fn, fs);
                            fail(errbuf, errlen, st, path, line, msg);
                            goto out;
                        }
                        got++;
                    }
                    pos += n;
                    while (pos < len && buf[pos] != '\n')
                        pos++;
                    if (pos < len)
                        pos++;
                    line++;
                }
            }
            /* distribute the row */
            {
                float *zr = g->z + i * nv;
                size_t k = 0;
                for (j = 0; j < h.nch; j++) {
                    double x = row[j];
                    switch (h.kind[j]) {
                    case CH_Z:
                        zr[k++] = isfinite(x) ? (float)x : NAN;
                        break;
                    case CH_PHI:
                        have_phi = 1;
                        g->cphi[i] = x; /* the angle for now */
                        break;
                    case CH_SLOPE:
                        have_slope = 1;
                        g->refz[i] = x; /* the slope for now */
                        break;
                    default:
                        have_bank = 1;
                        g->bank[i] = x;
                        break;
                    }
                    if (h.kind[j] != CH_Z && !isfinite(x) &&
                        (i > 0 || h.kind[j] == CH_BANK)) {
                        snprintf(msg, sizeof msg, "row %zu: a missing or non-finite "
                                 "reference-line value (phi, slope or banking)", i + 1);
                        fail(errbuf, errlen, st, path, binary ? 0 : row_line, msg);
                        goto out;
                    }
                }
                /* missing heights: OpenCRG's keep-last */
                {
                    size_t firstv = nv;
                    for (k = 0; k < nv; k++)
                        if (!isnan(zr[k])) {
                            firstv = k;
                            break;
                        }
                    if (firstv == nv) {
                        snprintf(msg, sizeof msg, "row %zu has no valid height", i + 1);
                        fail(errbuf, errlen, st, path, binary ? 0 : row_line, msg);
                        goto out;
                    }
                    for (k = 0; k < nv; k++) {
                        if (isnan(zr[k])) {
                            zr[k] = k < firstv ? zr[firstv] : zr[k - 1];
                            if (nan_fill++ == 0) {
                                first_nan_line = binary ? 0 : row_line;
                                first_nan_row = (int)i + 1;
                            }
                        }
                    }
                }
            }
        }
        if (!binary) {
            /* anything but blank lines after the last row is an error */
            while (pos < len) {
                const char *s = buf + pos, *nl = memchr(s, '\n', len - pos);
                size_t n = nl ? (size_t)(nl - s) : len - pos, k;
                for (k = 0; k < n; k++)
                    if (s[k] != ' ' && s[k] != '\t' && s[k] != '\r') {
                        snprintf(msg, sizeof msg, "more data than the %zu rows "
                                 "REFERENCE_LINE_END_U gives", nu);
                        fail(errbuf, errlen, st, path, line, msg);
                        goto out;
                    }
                pos += n + (nl ? 1 : 0);
                line++;
            }
        }
        /* reference line: headings, points, heights, banking */
        if (have_phi) {
            g->cphi[0] = g->cphi[1];
            for (i = 0; i < nu; i++) {
                double ph = g->cphi[i];
                g->cphi[i] = cos(ph);
                g->sphi[i] = sin(ph);
            }
        } else {
            g->cphi = g->sphi = NULL;
        }
        g->cphi0 = cos(h.start_phi);
        g->sphi0 = sin(h.start_phi);
        g->px[0] = h.start_x;
        g->py[0] = h.start_y;
        for (i = 1; i < nu; i++) {
            g->px[i] = g->px[i - 1] + h.inc * (have_phi ? g->cphi[i] : g->cphi0);
            g->py[i] = g->py[i - 1] + h.inc * (have_phi ? g->sphi[i] : g->sphi0);
        }
        if (have_slope || h.start_s != 0.0 || h.start_z != 0.0) {
            double zprev = h.start_z;
            for (i = 0; i < nu; i++) {
                double s = have_slope ? g->refz[i] : h.start_s;
                double zi = i == 0 ? h.start_z : zprev + s * h.inc;
                g->refz[i] = zi;
                zprev = zi;
            }
        } else {
            g->refz = NULL;
        }
        if (!have_bank)
            g->bank = NULL;
        g->bank_const = h.start_b;
    }
    /* the tile bounds (mfmc_road_max_height): a height inside cell j interpolates the nodes
     * j-1 .. j+2 of each direction, N = z + refz(u) + banking(u) v, as sum W N with sum W = 1
     * (the weights reproduce constants and v); the cubic weights of one direction have
     * negative parts of at most t (1 - t) / 2 <= 1/8 (also with the one-sided end slopes),
     * so sum |W| <= 1.25^2 and the negative weights add at most (1.25^2 - 1) / 2 = 0.28125
     * of the nodes' range (bilinear: none).  Over the 5 x 5 nodes of a tile's 2 x 2 cells,
     * plus 1e-12 (1 + |max|) for the rounding of an evaluation, rounded up to a float. */
    segment_boxes(g, g->tile, (nu / 2) * (nv / 2));
    if (g->cphi || !g->v_uniform) {
        g->tile = NULL;
    } else {
        double over = interp == MFMC_ROAD_SMOOTH ? 0.28125 : 0.0;
        size_t p, q;
        for (p = 0; p < nu / 2; p++)
            for (q = 0; q < nv / 2; q++) {
                size_t i0 = 2 * p >= 1 ? 2 * p - 1 : 0, i1 = 2 * p + 3 < nu ? 2 * p + 3 : nu - 1;
                size_t j0 = 2 * q >= 1 ? 2 * q - 1 : 0, j1 = 2 * q + 3 < nv ? 2 * q + 3 : nv - 1;
                double hi = -HUGE_VAL, lo = HUGE_VAL, bound;
                float f;
                for (i = i0; i <= i1; i++) {
                    double b = g->bank ? g->bank[i] : g->bank_const;
                    double rz = g->refz ? g->refz[i] : 0.0;
                    for (j = j0; j <= j1; j++) {
                        double zn = (double)g->z[i * nv + j] + rz + b * g->v[j];
                        hi = zn > hi ? zn : hi;
                        lo = zn < lo ? zn : lo;
                    }
                }
                bound = hi + over * (hi - lo) + 1e-12 * (1.0 + fabs(hi));
                f = (float)bound;
                if ((double)f < bound)
                    f = nextafterf(f, HUGE_VALF);
                g->tile[p * (nv / 2) + q] = f;
            }
    }
    /* the curvature bound (mfmc_road_max_curvature): the Hermite interpolant's second
     * derivative at a cell end is 2 D(k) - D(k+1) in second differences D, so at most 3
     * times the largest one; Gershgorin adds the mixed term */
    if (interp != MFMC_ROAD_SMOOTH || g->cphi) {
        g->max_curv = HUGE_VAL;
    } else {
        double duu = 0.0, dvv = 0.0, duv = 0.0, vmax = fabs(g->v[0]) > fabs(g->v[nv - 1])
                                                           ? fabs(g->v[0]) : fabs(g->v[nv - 1]);
        double hv = HUGE_VAL;
        for (j = 1; j < nv; j++)
            if (g->v[j] - g->v[j - 1] < hv)
                hv = g->v[j] - g->v[j - 1];
        for (i = 0; i < nu; i++) {
            const float *zr = g->z + i * nv;
            for (j = 0; j < nv; j++) {
                if (i >= 1 && i + 1 < nu) {
                    double d = fabs((double)zr[j + nv] - 2.0 * (double)zr[j] + (double)zr[j - nv]);
                    if (d > duu)
                        duu = d;
                }
                if (j >= 1 && j + 1 < nv) {
                    double d = fabs((double)zr[j + 1] - 2.0 * (double)zr[j] + (double)zr[j - 1]);
                    if (d > dvv)
                        dvv = d;
                }
                if (i + 1 < nu && j + 1 < nv) {
                    double d = fabs((double)zr[j + nv + 1] - (double)zr[j + nv] - (double)zr[j + 1] +
                                    (double)zr[j]);
                    if (d > duv)
                        duv = d;
                }
            }
        }
        g->max_curv = 3.0 * (duu / (g->du * g->du) + dvv / (hv * hv) + duv / (g->du * hv));
        {
            /* the reference line's height and the banking b(u) v: z_uu += refz'' + b'' v,
             * z_uv += b' */
            double extra = 0.0;
            for (i = 1; i + 1 < nu; i++) {
                double r2 = g->refz ? fabs(g->refz[i + 1] - 2.0 * g->refz[i] + g->refz[i - 1])
                                    : 0.0;
                double b2 = g->bank ? fabs(g->bank[i + 1] - 2.0 * g->bank[i] + g->bank[i - 1])
                                    : 0.0;
                double b1 = g->bank ? fabs(g->bank[i + 1] - g->bank[i]) : 0.0;
                double e = 3.0 * (r2 + b2 * vmax) / (g->du * g->du) + 3.0 * b1 / g->du;
                if (e > extra)
                    extra = e;
            }
            g->max_curv += extra;
        }
    }
    g->digest = grid_digest(g);
    st = MFMC_OK;
    if (nan_fill || h.opts_lines || h.ignored_keys) {
        size_t o = 0;
        warn = 1;
        if (errbuf && errlen)
            errbuf[0] = '\0';
        if (nan_fill && errbuf && o < errlen) {
            if (first_nan_line > 0)
                snprintf(errbuf + o, errlen - o, "%s:%d: %zu missing heights replaced by "
                         "their neighbours (OpenCRG keep-last; first in row %d); ", path,
                         first_nan_line, nan_fill, first_nan_row);
            else
                snprintf(errbuf + o, errlen - o, "%s: %zu missing heights replaced by their "
                         "neighbours (OpenCRG keep-last; first in row %d); ", path, nan_fill,
                         first_nan_row);
            o = strlen(errbuf);
        }
        if (h.opts_lines && errbuf && o < errlen) {
            snprintf(errbuf + o, errlen - o, "%s:%d: $ROAD_CRG_OPTS / $ROAD_CRG_MODS not "
                     "applied (%d lines; OpenCRG's defaults used); ", path,
                     h.opts_first_line, h.opts_lines);
            o = strlen(errbuf);
        }
        if (h.ignored_keys && errbuf && o < errlen) {
            snprintf(errbuf + o, errlen - o, "%s:%d: %d header keys not used for the grid "
                     "(first: %s); ", path, h.ignored_first_line, h.ignored_keys,
                     h.ignored_first);
        }
    }
    if (warn)
        st = MFMC_WARNING;
out:
    if (row)
        mfmc_road__realloc(a, row, h.nch * sizeof *row, 0);
    header_free(a, &h);
    return st;
}

void mfmc_road__grid_free(mfmc_road *r)
{
    if (r->block)
        mfmc_road__realloc(&r->alloc, r->block, r->block_size, 0);
    r->block = NULL;
}

/* ---- evaluation ------------------------------------------------------------------------ */

/* The slope at node k of a 1D interpolant as a z_{k-1} + b z_k + c z_{k+1} (three-point
 * difference, exact for quadratics; one-sided at the ends). */
static void node_slope(const double *g, size_t n, size_t k, double *a, double *b, double *c)
{
    if (k == 0) {
        double hr = g[1] - g[0];
        *a = 0.0;
        *b = -1.0 / hr;
        *c = 1.0 / hr;
    } else if (k == n - 1) {
        double hl = g[k] - g[k - 1];
        *a = -1.0 / hl;
        *b = 1.0 / hl;
        *c = 0.0;
    } else {
        double hl = g[k] - g[k - 1], hr = g[k + 1] - g[k];
        *a = -hr / (hl * (hl + hr));
        *c = hl / (hr * (hl + hr));
        *b = -(*a + *c);
    }
}

/* Weights w[0..3] of nodes j-1 .. j+2 (and dw, their derivatives) for x in cell j. */
static void weights(const double *g, size_t n, size_t j, double x, int smooth, double w[4],
                    double dw[4], double ddw[4])
{
    double h = g[j + 1] - g[j], t = (x - g[j]) / h;
    ddw[0] = ddw[1] = ddw[2] = ddw[3] = 0.0;
    if (!smooth) {
        w[0] = w[3] = dw[0] = dw[3] = 0.0;
        w[1] = 1.0 - t;
        w[2] = t;
        dw[1] = -1.0 / h;
        dw[2] = 1.0 / h;
        return;
    }
    {
        double t2 = t * t, t3 = t2 * t;
        double h00 = 2 * t3 - 3 * t2 + 1, h10 = t3 - 2 * t2 + t, h01 = -2 * t3 + 3 * t2,
               h11 = t3 - t2;
        double d00 = (6 * t2 - 6 * t) / h, d10 = (3 * t2 - 4 * t + 1) / h,
               d01 = (-6 * t2 + 6 * t) / h, d11 = (3 * t2 - 2 * t) / h;
        double e00 = (12 * t - 6) / (h * h), e10 = (6 * t - 4) / (h * h),
               e01 = (-12 * t + 6) / (h * h), e11 = (6 * t - 2) / (h * h);
        double a0, b0, c0, a1, b1, c1;
        node_slope(g, n, j, &a0, &b0, &c0);
        node_slope(g, n, j + 1, &a1, &b1, &c1);
        w[0] = h10 * h * a0;
        w[1] = h00 + h10 * h * b0 + h11 * h * a1;
        w[2] = h01 + h10 * h * c0 + h11 * h * b1;
        w[3] = h11 * h * c1;
        dw[0] = d10 * h * a0;
        dw[1] = d00 + d10 * h * b0 + d11 * h * a1;
        dw[2] = d01 + d10 * h * c0 + d11 * h * b1;
        dw[3] = d11 * h * c1;
        ddw[0] = e10 * h * a0;
        ddw[1] = e00 + e10 * h * b0 + e11 * h * a1;
        ddw[2] = e01 + e10 * h * c0 + e11 * h * b1;
        ddw[3] = e11 * h * c1;
    }
}

/* The weights of weights_uniform (smooth) alone. */
static void hermite_values(double t, double w[4])
{
    double t2 = t * t, t3 = t2 * t;
    double h00 = 2 * t3 - 3 * t2 + 1, h10 = t3 - 2 * t2 + t, h01 = -2 * t3 + 3 * t2,
           h11 = t3 - t2;
    w[0] = -0.5 * h10;
    w[1] = h00 - 0.5 * h11;
    w[2] = h01 + 0.5 * h10;
    w[3] = 0.5 * h11;
}

/* The same weights on a uniform grid away from its ends (nodes j-1 .. j+2 all inside):
 * the node slopes are central differences, (z[k+1] - z[k-1]) / 2h, so no division. */
static inline void weights_uniform(double t, double inv_h, int smooth, double w[4], double dw[4],
                            double ddw[4])
{
    ddw[0] = ddw[1] = ddw[2] = ddw[3] = 0.0;
    if (!smooth) {
        w[0] = w[3] = dw[0] = dw[3] = 0.0;
        w[1] = 1.0 - t;
        w[2] = t;
        dw[1] = -inv_h;
        dw[2] = inv_h;
        return;
    }
    hermite_values(t, w);
    {
        double t2 = t * t;
        double d00 = 6 * t2 - 6 * t, d10 = 3 * t2 - 4 * t + 1, d01 = -6 * t2 + 6 * t,
               d11 = 3 * t2 - 2 * t;
        dw[0] = -0.5 * d10 * inv_h;
        dw[1] = (d00 - 0.5 * d11) * inv_h;
        dw[2] = (d01 + 0.5 * d10) * inv_h;
        dw[3] = 0.5 * d11 * inv_h;
        {
            double h2 = inv_h * inv_h, e00 = 12 * t - 6, e10 = 6 * t - 4, e11 = 6 * t - 2;
            ddw[0] = -0.5 * e10 * h2;
            ddw[1] = (e00 - 0.5 * e11) * h2;
            ddw[2] = (-e00 + 0.5 * e10) * h2;
            ddw[3] = 0.5 * e11 * h2;
        }
    }
}

/* The cell of x in nodes g (clamped); *clipped when x lay outside. */
static size_t cell(const double *g, size_t n, double x, int uniform, double g0, double dg)
{
    size_t j;
    if (uniform) {
        double f = floor((x - g0) / dg);
        j = f < 0.0 ? 0 : (f > (double)(n - 2) ? n - 2 : (size_t)f);
    } else {
        size_t lo = 0, hi = n - 1;
        while (hi - lo > 1) {
            size_t mid = (lo + hi) / 2;
            if (g[mid] <= x)
                lo = mid;
            else
                hi = mid;
        }
        j = lo;
    }
    return j;
}

/* The cell (ju, jv) of (u, v) on a grid with uniform long sections and the coordinates
 * tu, tv in [0, 1) inside it, when its 4 x 4 nodes ju-1 .. ju+2, jv-1 .. jv+2 all lie
 * inside the grid (1; 0 elsewhere): the smooth surface's fast paths. */
static inline int interior_cell(const mfmc_road_grid *g, double u, double v, size_t *ju,
                                size_t *jv, double *tu, double *tv)
{
    double fu = (u - g->u0) * g->inv_du, fv = (v - g->v[0]) * g->inv_dv;
    long iu, iv; /* (signed: one instruction each way, where size_t takes several) */
    if (!(fu >= 1.0 && fu < (double)((long)g->nu - 2) && fv >= 1.0 &&
          fv < (double)((long)g->nv - 2)))
        return 0;
    iu = (long)fu;
    iv = (long)fv;
    *tu = fu - (double)iu;
    *tv = fv - (double)iv;
    *ju = (size_t)iu;
    *jv = (size_t)iv;
    return 1;
}

/* The smooth surface's height alone inside the grid (interior_cell; the contact routine's
 * samples): the Hermite weights of hermite_values without their derivatives, the 4 x 4
 * nodes, the reference line's height and the banking.  1 with *z, 0 outside the interior
 * cells. */
static inline int interior_height(const mfmc_road_grid *g, double u, double v, double *z)
{
    size_t ju, jv, a;
    double tu, tv, w1[4], w2[4], zh = 0.0;
    const float *zr;
    if (!interior_cell(g, u, v, &ju, &jv, &tu, &tv))
        return 0;
    zr = g->z + (ju - 1) * g->nv + (jv - 1);
    hermite_values(tu, w1);
    hermite_values(tv, w2);
    for (a = 0; a < 4; a++, zr += g->nv)
        zh += w1[a] * (w2[0] * (double)zr[0] + w2[1] * (double)zr[1] +
                       w2[2] * (double)zr[2] + w2[3] * (double)zr[3]);
    if (g->refz || g->bank) {
        double bk = g->bank_const;
        if (g->bank)
            bk = w1[0] * g->bank[ju - 1] + w1[1] * g->bank[ju] + w1[2] * g->bank[ju + 1] +
                 w1[3] * g->bank[ju + 2];
        if (g->refz)
            zh += w1[0] * g->refz[ju - 1] + w1[1] * g->refz[ju] + w1[2] * g->refz[ju + 1] +
                  w1[3] * g->refz[ju + 2];
        zh += bk * v;
    } else {
        zh += g->bank_const * v;
    }
    *z = zh;
    return 1;
}

/* The Catmull-Rom form of the smooth weights (hermite_values): sum_k w_k(t) z[k] over the
 * nodes j-1 .. j+2 as sum_i p[i] t^i. */
static inline void catmull_rom(double z0, double z1, double z2, double z3, double p[4])
{
    p[0] = z1;
    p[1] = 0.5 * (z2 - z0);
    p[2] = z0 - 2.5 * z1 + 2.0 * z2 - 0.5 * z3;
    p[3] = 0.5 * (z3 - z0) + 1.5 * (z1 - z2);
}

/* The cache's polynomials (mfmc_road_cache.coef): the height sum c[4 j + i] tu^i tv^j
 * over the cell's coordinates tu, tv in [0, 1) -- stored by the power of tv first, so that
 * the four sums over tv (one per power of tu) are one vector operation per power of tv
 * (mfmc_road__grid_cached) -- then the reference-line height and the banking as sums of
 * tu^i. */
#define CACHE_REFZ 16
#define CACHE_BANK 20

/* The polynomials of cell (ju, jv) (nodes ju-1 .. ju+2, jv-1 .. jv+2 all inside; zr: the
 * first). */
static void cache_build(const mfmc_road_grid *g, size_t ju, size_t jv, const float *zr,
                        mfmc_road_cache *pc)
{
    /* along v (column b of row a: z[b][a]), the four rows at once -- y[j][a], the power
     * tv^j of row a -- then along u for each power of tv */
    double z[4][4], y[4][4], *c = pc->coef;
    size_t a, b, j;
    for (a = 0; a < 4; a++, zr += g->nv)
        for (b = 0; b < 4; b++)
            z[b][a] = (double)zr[b];
    for (a = 0; a < 4; a++) {
        y[0][a] = z[1][a];
        y[1][a] = 0.5 * (z[2][a] - z[0][a]);
        y[2][a] = z[0][a] - 2.5 * z[1][a] + 2.0 * z[2][a] - 0.5 * z[3][a];
        y[3][a] = 0.5 * (z[3][a] - z[0][a]) + 1.5 * (z[1][a] - z[2][a]);
    }
    for (j = 0; j < 4; j++) /* (catmull_rom's formulas, the same roundings) */
        catmull_rom(y[j][0], y[j][1], y[j][2], y[j][3], c + 4 * j);
    if (g->refz)
        catmull_rom(g->refz[ju - 1], g->refz[ju], g->refz[ju + 1], g->refz[ju + 2],
                    c + CACHE_REFZ);
    else
        c[CACHE_REFZ] = c[CACHE_REFZ + 1] = c[CACHE_REFZ + 2] = c[CACHE_REFZ + 3] = 0.0;
    if (g->bank) {
        catmull_rom(g->bank[ju - 1], g->bank[ju], g->bank[ju + 1], g->bank[ju + 2],
                    c + CACHE_BANK);
    } else {
        c[CACHE_BANK] = g->bank_const;
        c[CACHE_BANK + 1] = c[CACHE_BANK + 2] = c[CACHE_BANK + 3] = 0.0;
    }
    pc->grid = g->digest;
    pc->cell_u = (double)ju;
    pc->cell_v = (double)jv;
}

/* The grid's digest (mfmc_road_cache): every height, reference-line height and banking
 * value and the grid's shape, 64 bits at a time through a multiply-xorshift mix. */
static unsigned long long mix64(unsigned long long h, unsigned long long w)
{
    h ^= w + 0x9e3779b97f4a7c15ull + (h << 6) + (h >> 2);
    h *= 0xbf58476d1ce4e5b9ull;
    return h ^ (h >> 31);
}

static unsigned long long bits_of(double x)
{
    unsigned long long u;
    memcpy(&u, &x, sizeof u);
    return u;
}

static unsigned long long grid_digest(const mfmc_road_grid *g)
{
    unsigned long long h = mix64(mix64(0x243f6a8885a308d3ull, g->nu), g->nv);
    size_t i, n = g->nu * g->nv;
    for (i = 0; i + 1 < n; i += 2) {
        unsigned int a, b;
        memcpy(&a, &g->z[i], sizeof a);
        memcpy(&b, &g->z[i + 1], sizeof b);
        h = mix64(h, ((unsigned long long)a << 32) | b);
    }
    if (i < n) {
        unsigned int a;
        memcpy(&a, &g->z[i], sizeof a);
        h = mix64(h, a);
    }
    for (i = 0; i < g->nu; i++)
        h = mix64(h, (g->refz ? bits_of(g->refz[i]) : 1) ^ (g->bank ? bits_of(g->bank[i]) : 3));
    return mix64(h, bits_of(g->bank_const));
}

/* A cubic sum p[i] t^i, its first and second derivative. */
static inline void cubic3(const double p[4], double t, double *f, double *df, double *ddf)
{
    /* Estrin's scheme (t^2 beside the linear parts: a shorter chain than Horner's) */
    double t2 = t * t;
    *f = (p[0] + t * p[1]) + t2 * (p[2] + t * p[3]);
    *df = (p[1] + 2.0 * t * p[2]) + 3.0 * t2 * p[3];
    *ddf = 2.0 * p[2] + 6.0 * t * p[3];
}

/* Where the cache applies (a smooth grid on a straight line with uniform long sections):
 * (u, v) of (x, y), and 1 with the cell coordinates tu, tv when the point lies in the cell
 * the cache holds, 0 when not; -1 where the cache does not apply.  fu - ju in [0, 1) is
 * floor(fu) = ju (the difference is exact), and tu is interior_cell's (a held cell is an
 * interior one). */
static inline int held_cell(const mfmc_road_grid *g, double x, double y,
                            const mfmc_road_cache *pc, double *u, double *v, double *tu,
                            double *tv)
{
    if (g->cphi || !g->v_uniform || g->interp != MFMC_ROAD_SMOOTH)
        return -1;
    mfmc_road__straight_uv(g, x, y, u, v);
    *tu = (*u - g->u0) * g->inv_du - pc->cell_u;
    *tv = (*v - g->v[0]) * g->inv_dv - pc->cell_v;
    return pc->grid == g->digest && pc->cell_u > 0.0 && *tu >= 0.0 && *tu < 1.0 &&
           *tv >= 0.0 && *tv < 1.0;
}

int mfmc_road__grid_cached(const mfmc_road_grid *g, double x, double y,
                           mfmc_road_cache *pc, double *z, double *dzdx, double *dzdy,
                           double hs[3])
{
    double cs, sn, u, v, tu, tv, tv2, zu, zv, zuu, zuv, zvv, zz, du2;
    double p[4], q[4], r[4], rz, drz, ddrz, bk, dbk, ddbk;
    const double *c = pc->coef;
    size_t i;
    int held = held_cell(g, x, y, pc, &u, &v, &tu, &tv);
    if (held < 0)
        return -1;
    if (!held) {
        size_t ju, jv;
        if (!interior_cell(g, u, v, &ju, &jv, &tu, &tv))
            return -1;
        cache_build(g, ju, jv, g->z + (ju - 1) * g->nv + (jv - 1), pc);
    }
    cs = g->cphi0;
    sn = g->sphi0;
    /* along v for each power of tu (p, q, r: the value, first and second derivative;
     * Estrin's scheme, tv^2 beside the linear parts), then along u */
    tv2 = tv * tv;
    for (i = 0; i < 4; i++) {
        p[i] = (c[i] + tv * c[4 + i]) + tv2 * (c[8 + i] + tv * c[12 + i]);
        q[i] = (c[4 + i] + 2.0 * tv * c[8 + i]) + 3.0 * tv2 * c[12 + i];
        r[i] = 2.0 * c[8 + i] + 6.0 * tv * c[12 + i];
    }
    cubic3(p, tu, &zz, &zu, &zuu);
    {
        double tu2 = tu * tu;
        zv = (q[0] + tu * q[1]) + tu2 * (q[2] + tu * q[3]);
        zuv = (q[1] + 2.0 * tu * q[2]) + 3.0 * tu2 * q[3];
        zvv = (r[0] + tu * r[1]) + tu2 * (r[2] + tu * r[3]);
    }
    if (g->refz || g->bank) {
        cubic3(c + CACHE_REFZ, tu, &rz, &drz, &ddrz);
        cubic3(c + CACHE_BANK, tu, &bk, &dbk, &ddbk);
    } else { /* (what the polynomials 0 and bank_const give) */
        rz = drz = ddrz = dbk = ddbk = 0.0;
        bk = g->bank_const;
    }
    /* from cell coordinates to metres; the reference line's height and banking b(u) v */
    du2 = g->inv_du * g->inv_du;
    *z = zz + rz + bk * v;
    zu = (zu + drz) * g->inv_du + dbk * g->inv_du * v;
    zuu = (zuu + ddrz) * du2 + ddbk * du2 * v;
    zv = zv * g->inv_dv + bk;
    zuv = zuv * g->inv_du * g->inv_dv + dbk * g->inv_du;
    zvv = zvv * (g->inv_dv * g->inv_dv);
    if (sn == 0.0 && cs == 1.0) {
        /* a line along x: the rotations below are the identity, and these their values bit
         * for bit (up to the sign of a zero) */
        *dzdx = zu;
        *dzdy = zv;
        hs[0] = zuu;
        hs[1] = zuv;
        hs[2] = zvv;
        return 0;
    }
    *dzdx = zu * cs - zv * sn;
    *dzdy = zu * sn + zv * cs;
    hs[0] = zuu * cs * cs - 2.0 * zuv * cs * sn + zvv * sn * sn;
    hs[1] = (zuu - zvv) * cs * sn + zuv * (cs * cs - sn * sn);
    hs[2] = zuu * sn * sn + 2.0 * zuv * cs * sn + zvv * cs * cs;
    return 0;
}

int mfmc_road__grid_height_cached(const mfmc_road_grid *g, double x, double y,
                                  const mfmc_road_cache *pc, double *z)
{
    double u, v, tu, tv;
    int held = held_cell(g, x, y, pc, &u, &v, &tu, &tv);
    if (held < 0)
        return -1;
    if (held) {
        const double *c = pc->coef;
        double tv2 = tv * tv, tu2 = tu * tu, p[4], rz = 0.0, bk = g->bank_const;
        size_t i;
        for (i = 0; i < 4; i++)
            p[i] = (c[i] + tv * c[4 + i]) + tv2 * (c[8 + i] + tv * c[12 + i]);
        if (g->refz || g->bank) {
            const double *r = c + CACHE_REFZ, *b = c + CACHE_BANK;
            rz = (r[0] + tu * r[1]) + tu2 * (r[2] + tu * r[3]);
            bk = (b[0] + tu * b[1]) + tu2 * (b[2] + tu * b[3]);
        }
        *z = (p[0] + tu * p[1]) + tu2 * (p[2] + tu * p[3]) + rz + bk * v;
        return 0;
    }
    return interior_height(g, u, v, z) ? 0 : -1;
}

/* Segment i tried for (x, y): kept when nearer than *bestd, or as near with a lower index
 * (so that any order of trial gives the scan's answer: the first of the nearest). */
static inline void segment_try(const mfmc_road_grid *g, double x, double y, size_t i,
                               size_t *best, double *bestd, double *bt)
{
    double dx = x - g->px[i - 1], dy = y - g->py[i - 1];
    double t = dx * g->cphi[i] + dy * g->sphi[i];
    double tc = t < 0.0 ? 0.0 : (t > g->du ? g->du : t);
    double ex = dx - tc * g->cphi[i], ey = dy - tc * g->sphi[i];
    double d = ex * ex + ey * ey;
    if (d < *bestd || (d == *bestd && i < *best)) {
        *bestd = d;
        *best = i;
        *bt = t;
    }
}

void mfmc_road__nearest_segment_scan(const mfmc_road_grid *g, double x, double y,
                                     size_t *best, double *t)
{
    size_t i;
    double bestd = HUGE_VAL;
    *best = 1;
    *t = 0.0;
    for (i = 1; i < g->nu; i++)
        segment_try(g, x, y, i, best, &bestd, t);
}

/* The squared distance from (x, y) to block b's box: a lower bound of every computed
 * distance of its segments (the box is 1e-6 m wider than the segments, far more than the
 * rounding of a distance, ~1e-16 of the coordinates). */
static inline double box_dist2(const float *box, double x, double y)
{
    double ex = (double)box[0] - x, fx = x - (double)box[1];
    double ey = (double)box[2] - y, fy = y - (double)box[3];
    double dx = ex > fx ? ex : fx, dy = ey > fy ? ey : fy;
    dx = dx > 0.0 ? dx : 0.0;
    dy = dy > 0.0 ? dy : 0.0;
    return dx * dx + dy * dy;
}

/* Block b: its sub-blocks of SEG_SUB segments whose boxes are not farther than the best
 * distance, the nearest first. */
static void block_try(const mfmc_road_grid *g, double x, double y, size_t b, size_t *best,
                      double *bestd, double *bt)
{
    const float *sub = g->seg_box + 4 * (g->nseg_box + b * (SEG_BLOCK / SEG_SUB));
    double d[SEG_BLOCK / SEG_SUB];
    size_t k, kn = 0, ns = 0, i0 = 1 + b * SEG_BLOCK;
    for (k = 0; k < SEG_BLOCK / SEG_SUB && i0 + k * SEG_SUB < g->nu; k++, ns++) {
        d[k] = box_dist2(sub + 4 * k, x, y);
        if (d[k] < d[kn])
            kn = k;
    }
    for (k = 0; k <= ns; k++) {
        size_t s = k == 0 ? kn : k - 1, i, end;
        if ((k > 0 && s == kn) || d[s] > *bestd)
            continue;
        i = i0 + s * SEG_SUB;
        end = i + SEG_SUB < g->nu ? i + SEG_SUB : g->nu;
        for (; i < end; i++)
            segment_try(g, x, y, i, best, bestd, bt);
    }
}

void mfmc_road__nearest_segment(const mfmc_road_grid *g, double x, double y, size_t *best,
                                double *t)
{
    size_t b, first = 0;
    double bestd = HUGE_VAL, lo = HUGE_VAL, lb[64];
    if (!g->seg_box) {
        mfmc_road__nearest_segment_scan(g, x, y, best, t);
        return;
    }
    /* the block of the nearest box first, for a small best distance to skip the others by;
     * then every block whose box is not farther (ties included), in order (the boxes'
     * distances kept for up to 64 blocks, computed again beyond) */
    for (b = 0; b < g->nseg_box; b++) {
        double d = box_dist2(g->seg_box + 4 * b, x, y);
        if (b < 64)
            lb[b] = d;
        if (d < lo) {
            lo = d;
            first = b;
        }
    }
    *best = g->nu; /* (above every index: the first segment tried is kept) */
    *t = 0.0;
    block_try(g, x, y, first, best, &bestd, t);
    for (b = 0; b < g->nseg_box; b++)
        if (b != first && !((b < 64 ? lb[b] : box_dist2(g->seg_box + 4 * b, x, y)) > bestd))
            block_try(g, x, y, b, best, &bestd, t);
}

/* The box of the reference-line points i0 .. i1 (the segments i0+1 .. i1) into box[4]. */
static void points_box(const mfmc_road_grid *g, size_t i0, size_t i1, float box[4])
{
    double xl = HUGE_VAL, xh = -HUGE_VAL, yl = HUGE_VAL, yh = -HUGE_VAL;
    size_t i;
    for (i = i0; i <= i1; i++) {
        xl = g->px[i] < xl ? g->px[i] : xl;
        xh = g->px[i] > xh ? g->px[i] : xh;
        yl = g->py[i] < yl ? g->py[i] : yl;
        yh = g->py[i] > yh ? g->py[i] : yh;
    }
    box[0] = nextafterf((float)(xl - 1e-6), -HUGE_VALF);
    box[1] = nextafterf((float)(xh + 1e-6), HUGE_VALF);
    box[2] = nextafterf((float)(yl - 1e-6), -HUGE_VALF);
    box[3] = nextafterf((float)(yh + 1e-6), HUGE_VALF);
}

/* The boxes of seg_box for a curved line whose tile memory holds them: nb blocks, then
 * SEG_BLOCK / SEG_SUB sub-blocks per block. */
static void segment_boxes(mfmc_road_grid *g, float *mem, size_t mem_floats)
{
    size_t nseg = g->nu - 1, nb = (nseg + SEG_BLOCK - 1) / SEG_BLOCK, b, k;
    const size_t per = SEG_BLOCK / SEG_SUB;
    g->seg_box = NULL;
    g->nseg_box = 0;
    if (!g->cphi || g->nu < 2 || 4 * nb * (1 + per) > mem_floats)
        return;
    /* segment i runs from point i-1 to point i (px[i] = px[i-1] + du cos(phi[i])) */
    for (b = 0; b < nb; b++) {
        size_t i0 = b * SEG_BLOCK, i1 = i0 + SEG_BLOCK < nseg ? i0 + SEG_BLOCK : nseg;
        points_box(g, i0, i1, mem + 4 * b);
        for (k = 0; k < per && i0 + k * SEG_SUB < nseg; k++) {
            size_t j0 = i0 + k * SEG_SUB, j1 = j0 + SEG_SUB < nseg ? j0 + SEG_SUB : nseg;
            points_box(g, j0, j1, mem + 4 * (nb + b * per + k));
        }
    }
    g->seg_box = mem;
    g->nseg_box = nb;
}

int mfmc_road__grid_eval(const mfmc_road_grid *g, double x, double y, double *z,
                         double *dzdx, double *dzdy, double hs[3])
{
    double u, v, cs, sn, uc, vc, wu[4], dwu[4], wv[4], dwv[4], zz = 0.0, zu = 0.0, zv = 0.0;
    double ddwu[4], ddwv[4], zuu = 0.0, zuv = 0.0, zvv = 0.0;
    size_t iu, iv, ru[4], cv[4], a, b;
    int flags = 0, smooth = g->interp == MFMC_ROAD_SMOOTH;

    /* (x, y) -> (u, v) */
    if (!g->cphi) {
        cs = g->cphi0;
        sn = g->sphi0;
        mfmc_road__straight_uv(g, x, y, &u, &v);
    } else {
        size_t best;
        double bt;
        mfmc_road__nearest_segment(g, x, y, &best, &bt);
        cs = g->cphi[best];
        sn = g->sphi[best];
        u = g->u[best - 1] + bt;
        v = -(x - g->px[best - 1]) * sn + (y - g->py[best - 1]) * cs;
    }
    if (!dzdx && smooth && g->v_uniform && interior_height(g, u, v, z))
        return 0;
    uc = u < g->u[0] ? g->u[0] : (u > g->u[g->nu - 1] ? g->u[g->nu - 1] : u);
    vc = v < g->v[0] ? g->v[0] : (v > g->v[g->nv - 1] ? g->v[g->nv - 1] : v);
    if (uc != u || vc != v)
        flags |= MFMC_ROAD_FLAG_OUTSIDE;
    {
        /* the cell: (uc - u0) / du >= 0, so truncation is floor */
        double fu = (uc - g->u0) * g->inv_du, tu, tv = 0.0;
        iu = (size_t)fu;
        if (iu > g->nu - 2)
            iu = g->nu - 2;
        tu = fu - (double)iu;
        if (g->v_uniform) {
            double fv = (vc - g->v[0]) * g->inv_dv;
            iv = (size_t)fv;
            if (iv > g->nv - 2)
                iv = g->nv - 2;
            tv = fv - (double)iv;
        } else {
            iv = cell(g->v, g->nv, vc, 0, 0.0, 0.0);
        }
        if (iu >= 1 && iu + 2 < g->nu)
            weights_uniform(tu, g->inv_du, smooth, wu, dwu, ddwu);
        else
            weights(g->u, g->nu, iu, uc, smooth, wu, dwu, ddwu);
        if (g->v_uniform && iv >= 1 && iv + 2 < g->nv)
            weights_uniform(tv, g->inv_dv, smooth, wv, dwv, ddwv);
        else
            weights(g->v, g->nv, iv, vc, smooth, wv, dwv, ddwv);
    }
    {
        /* the 4 x 4 nodes of the cell (beyond the ends the weight is 0: any valid index) */
        double zq[4][4];
        if (iu >= 1 && iu + 2 < g->nu && iv >= 1 && iv + 2 < g->nv) {
            const float *zr = g->z + (iu - 1) * g->nv + (iv - 1);
            for (a = 0; a < 4; a++, zr += g->nv)
                for (b = 0; b < 4; b++)
                    zq[a][b] = (double)zr[b];
            for (a = 0; a < 4; a++)
                ru[a] = iu + a - 1;
        } else {
            for (a = 0; a < 4; a++) {
                size_t k = iu + a;
                ru[a] = k == 0 ? 0 : (k - 1 >= g->nu ? g->nu - 1 : k - 1);
                k = iv + a;
                cv[a] = k == 0 ? 0 : (k - 1 >= g->nv ? g->nv - 1 : k - 1);
            }
            for (a = 0; a < 4; a++)
                for (b = 0; b < 4; b++)
                    zq[a][b] = (double)g->z[ru[a] * g->nv + cv[b]];
        }
        for (a = 0; a < 4; a++) {
            double sr = wv[0] * zq[a][0] + wv[1] * zq[a][1] + wv[2] * zq[a][2] +
                        wv[3] * zq[a][3];
            zz += wu[a] * sr;
            if (dzdx) {
                double sv = dwv[0] * zq[a][0] + dwv[1] * zq[a][1] + dwv[2] * zq[a][2] +
                            dwv[3] * zq[a][3];
                double svv = ddwv[0] * zq[a][0] + ddwv[1] * zq[a][1] + ddwv[2] * zq[a][2] +
                             ddwv[3] * zq[a][3];
                zu += dwu[a] * sr;
                zv += wu[a] * sv;
                zuu += ddwu[a] * sr;
                zuv += dwu[a] * sv;
                zvv += wu[a] * svv;
            }
        }
    }
    /* the reference line's height refz(u) and the banking b(u) v, with the u weights */
    if (g->refz) {
        for (a = 0; a < 4; a++) {
            zz += wu[a] * g->refz[ru[a]];
            zu += dwu[a] * g->refz[ru[a]];
            zuu += ddwu[a] * g->refz[ru[a]];
        }
    }
    {
        double bk = g->bank_const, dbk = 0.0, ddbk = 0.0;
        if (g->bank) {
            bk = 0.0;
            for (a = 0; a < 4; a++) {
                bk += wu[a] * g->bank[ru[a]];
                dbk += dwu[a] * g->bank[ru[a]];
                ddbk += ddwu[a] * g->bank[ru[a]];
            }
        }
        zz += bk * vc;
        zu += dbk * vc;
        zuu += ddbk * vc;
        if (vc == v) {
            zv += bk;
            zuv += dbk;
        }
    }
    *z = zz;
    if (!dzdx)
        return flags;
    if (uc != u)
        zu = zuu = zuv = 0.0;
    if (vc != v)
        zv = zvv = zuv = 0.0;
    *dzdx = zu * cs - zv * sn;
    *dzdy = zu * sn + zv * cs;
    /* the Hessian rotated from (u, v) to (x, y): H = R Huv R^T */
    hs[0] = zuu * cs * cs - 2.0 * zuv * cs * sn + zvv * sn * sn;
    hs[1] = (zuu - zvv) * cs * sn + zuv * (cs * cs - sn * sn);
    hs[2] = zuu * sn * sn + 2.0 * zuv * cs * sn + zvv * cs * cs;
    return flags;
}
