/* One conclusion added to an output's fuzzy set: term, implication (-1: none), whether
   the term's membership is complemented before the implication (MATLAB's negative
   consequent), degree. */
typedef struct {
    int term;
    int imp;
    int comp;
    double deg;
} fz_ent;

/* An output's aggregated fuzzy set for one evaluation. */
typedef struct {
    const fz_ent *e;
    int n;
    int agg;
    double t, lo, hi;
} fz_set;

static inline double fz_implied(const fz_set *s, const fz_ent *a, double x) {
    const fz_term *tm = &FZ_TERMS[a->term];
    double m = fz_mf(tm->shape, &FZ_PARAMS[tm->p], tm->np, tm->h, x, s->t);
    if (a->comp) m = 1.0 - m;
    return fz_tnorm(a->imp < 0 ? 0 : a->imp, m, a->deg, s->t);
}

static inline double fz_set_mu(const fz_set *s, double x) {
    int k, agg = s->agg < 0 ? 0 : s->agg;
    double mu = 0.0;
    if (fz_nan(x)) return NAN;
    for (k = 0; k < s->n; k++) mu = fz_snorm(agg, mu, fz_implied(s, &s->e[k], x), s->t);
    return mu;
}

static inline double fz_sampled_centroid(const fz_set *s, int n) {
    double dx = (s->hi - s->lo) / (double)n, area = 0.0, xc = 0.0;
    int i;
    for (i = 0; i < n; i++) {
        double x = s->lo + ((double)i + 0.5) * dx, y = fz_set_mu(s, x);
        xc += y * x;
        area += y;
    }
    return xc / area;
}

static inline double fz_sampled_bisector(const fz_set *s, int n) {
    double dx = (s->hi - s->lo) / (double)n, la = 0.0, ra = 0.0, xl = s->lo, xr = s->hi;
    int left = 0, right = 0, i;
    for (i = 0; i < n; i++) {
        if (fz_le(s->t, la, ra)) {
            xl = s->lo + ((double)left + 0.5) * dx;
            la += fz_set_mu(s, xl);
            left++;
        } else {
            xr = s->hi - ((double)right + 0.5) * dx;
            ra += fz_set_mu(s, xr);
            right++;
        }
    }
    return (la * xr + ra * xl) / (la + ra);
}

/* MATLAB's defuzzification over n points x_i = lo + i step, both ends included (kinds
   as fz_maxima's, 0 centroid, 1 bisector): the midpoint where the set is 0 at every
   point; smallest and largest of maximum by magnitude, the first on a tie. */
static inline double fz_matlab(const fz_set *s, int kind, int n) {
    double lo = s->lo, hi = s->hi, step, total = 0.0, max = -INFINITY, sum = 0.0;
    int i, count = 0, best = -1;
    if (n < 2) n = 2;
    step = (hi - lo) / (double)(n - 1);
    for (i = 0; i < n; i++) {
        double m = fz_set_mu(s, lo + step * (double)i);
        total += m;
        max = m > max ? m : max;
    }
    if (total == 0.0) return (lo + hi) / 2.0;
    for (i = 0; i < n; i++) {
        double x = lo + step * (double)i, m = fz_set_mu(s, x);
        if (kind == 0) {
            sum += m * x;
        } else if (kind == 1) {
            sum += m;
            if (sum >= total / 2.0) return x;
        } else if (m == max) {
            if (kind == 2) {
                sum += (double)i;
                count++;
            } else if (best < 0 || (kind == 3 ? fabs(x) < fabs(lo + step * (double)best)
                                              : fabs(x) > fabs(lo + step * (double)best))) {
                best = i;
            }
        }
    }
    switch (kind) {
    case 0: return sum / total;
    case 1: return hi;
    case 2: return lo + step * sum / (double)count;
    default: return best < 0 ? NAN : lo + step * (double)best;
    }
}

/* The maxima over samples: kind 2 mean, 3 smallest, 4 largest; from a table (xs, ys)
   when given, else the set's membership at n sample points. */
static inline double fz_maxima(const fz_set *s, int kind, int n, const double *xs,
                               const double *ys) {
    double dx = (s->hi - s->lo) / (double)n, ymax = -1.0;
    double xsm = s->lo, xlg = s->hi;
    int same = 0, i;
    for (i = 0; i < n; i++) {
        double x = xs ? xs[i] : s->lo + ((double)i + 0.5) * dx;
        double y = ys ? ys[i] : fz_set_mu(s, x);
        if (kind == 3) {
            if (fz_gt(s->t, y, ymax)) { xsm = x; ymax = y; }
        } else if (kind == 4) {
            if (fz_ge(s->t, y, ymax)) { ymax = y; xlg = x; }
        } else if (fz_gt(s->t, y, ymax)) {
            ymax = y; xsm = x; xlg = x; same = 1;
        } else if (same && fz_eq(s->t, y, ymax)) {
            xlg = x;
        } else if (fz_lt(s->t, y, ymax)) {
            same = 0;
        }
    }
    return kind == 3 ? xsm : (kind == 4 ? xlg : 0.5 * (xlg + xsm));
}

static inline void fz_sort(double *v, int n) {
    int i, j;
    for (i = 1; i < n; i++) {
        double x = v[i];
        for (j = i; j > 0 && v[j - 1] > x; j--) v[j] = v[j - 1];
        v[j] = x;
    }
}

static inline int fz_dedup(double *v, int n) {
    int i, m = n > 0 ? 1 : 0;
    for (i = 1; i < n; i++)
        if (v[i] != v[m - 1]) v[m++] = v[i];
    return m;
}

/* Whether an entry's implied polyline stays within [0, 1]. */
static inline int fz_within_unit(const fz_ent *e) {
    const fz_term *tm = &FZ_TERMS[e->term];
    double lo = INFINITY, hi = -INFINITY, top;
    int i;
    if (tm->poly < 0) return 0;
    for (i = 0; i < tm->npoly; i++) {
        lo = fmin(lo, FZ_POLY[tm->poly + i][1]);
        hi = fmax(hi, FZ_POLY[tm->poly + i][1]);
    }
    top = e->imp == 1 ? hi * e->deg : fmin(hi, e->deg);
    return lo >= 0.0 && top <= 1.0;
}

static inline int fz_piecewise_linear(const fz_set *s) {
    int lin, k;
    if (s->n == 1) lin = s->agg < 0 || s->agg == 0 || fz_within_unit(&s->e[0]);
    else lin = s->agg == 0;
    if (!lin) return 0;
    for (k = 0; k < s->n; k++) {
        if (FZ_TERMS[s->e[k].term].poly < 0) return 0;
        if (!(s->e[k].imp < 0 || s->e[k].imp == 0 || s->e[k].imp == 1)) return 0;
    }
    return 1;
}

typedef struct {
    double points[FZ_MAX_POINTS];
    int npoints;
    double verts[FZ_MAX_VERTS][2];
    int ranges[FZ_MAX_ENTRIES][2];
    int cursors[FZ_MAX_ENTRIES];
    double lines[FZ_MAX_ENTRIES][2];
    double cuts[FZ_MAX_CUTS];
} fz_scratch;

static inline void fz_implied_polylines(const fz_set *s, fz_scratch *w) {
    int k, nv = 0, i, np = 2;
    w->points[0] = s->lo;
    w->points[1] = s->hi;
    for (k = 0; k < s->n; k++) {
        const fz_term *tm = &FZ_TERMS[s->e[k].term];
        double d = s->e[k].deg;
        int start = nv;
        for (i = 0; i < tm->npoly; i++) {
            const double *v = FZ_POLY[tm->poly + i];
            if (s->e[k].imp == 1) {
                w->verts[nv][0] = v[0];
                w->verts[nv][1] = v[1] * d;
                nv++;
                continue;
            }
            if (i > 0) {
                const double *u = FZ_POLY[tm->poly + i - 1];
                if ((u[1] - d) * (v[1] - d) < 0.0 && v[0] > u[0]) {
                    w->verts[nv][0] = u[0] + (d - u[1]) * (v[0] - u[0]) / (v[1] - u[1]);
                    w->verts[nv][1] = d;
                    nv++;
                }
            }
            w->verts[nv][0] = v[0];
            w->verts[nv][1] = fmin(v[1], d);
            nv++;
        }
        w->ranges[k][0] = start;
        w->ranges[k][1] = nv;
        for (i = start; i < nv; i++)
            if (w->verts[i][0] > s->lo && w->verts[i][0] < s->hi) w->points[np++] = w->verts[i][0];
    }
    fz_sort(w->points, np);
    w->npoints = fz_dedup(w->points, np);
}

static inline double fz_line_at(const double *l, double a, double b, double x) {
    return l[0] + (l[1] - l[0]) * ((x - a) / (b - a));
}

/* Calls the visitor for each linear piece of the upper envelope, in order (mode 0:
   moments; mode 1: the bisector's search). */
typedef struct {
    int mode;
    double area, first;
    double half, acc, result;
} fz_visit;

static inline int fz_visit_piece(fz_visit *v, double a, double b, double ya, double yb) {
    double m0, m1;
    fz_piece(a, b, ya, yb, &m0, &m1);
    if (v->mode == 0) {
        v->area += m0;
        v->first += m1;
        return 1;
    } else {
        double r, sl, t;
        if (v->acc + m0 < v->half) {
            v->acc += m0;
            return 1;
        }
        r = v->half - v->acc;
        sl = (yb - ya) / (b - a);
        if (fabs(sl) < 1e-300) {
            t = r / ya;
        } else {
            double disc = fmax(ya * ya + 2.0 * sl * r, 0.0);
            t = 2.0 * r / (ya + sqrt(disc));
        }
        v->result = a + fz_clamp(t, 0.0, b - a);
        return 0;
    }
}

static inline void fz_linear_pieces(const fz_set *s, fz_scratch *w, fz_visit *vis) {
    int p, k, i, j, c;
    fz_implied_polylines(s, w);
    for (k = 0; k < s->n; k++) w->cursors[k] = w->ranges[k][0];
    for (p = 0; p + 1 < w->npoints; p++) {
        double a = w->points[p], b = w->points[p + 1];
        int ncuts = 0;
        if (b <= a || fz_nan(b) || fz_nan(a)) continue;
        for (k = 0; k < s->n; k++) {
            int *cur = &w->cursors[k], end = w->ranges[k][1];
            const double *v;
            while (*cur + 1 < end && w->verts[*cur + 1][0] <= a) (*cur)++;
            v = w->verts[*cur];
            if (v[0] > a || *cur + 1 >= end) {
                w->lines[k][0] = v[1];
                w->lines[k][1] = v[1];
            } else {
                const double *u = w->verts[*cur + 1];
                double slope = (u[1] - v[1]) / (u[0] - v[0]);
                w->lines[k][0] = v[1] + slope * (a - v[0]);
                w->lines[k][1] = v[1] + slope * (b - v[0]);
            }
        }
        w->cuts[ncuts++] = a;
        for (i = 0; i < s->n; i++) {
            for (j = i + 1; j < s->n; j++) {
                double da = w->lines[i][0] - w->lines[j][0], db = w->lines[i][1] - w->lines[j][1];
                if (da * db < 0.0) w->cuts[ncuts++] = a + da / (da - db) * (b - a);
            }
        }
        w->cuts[ncuts++] = b;
        if (ncuts > 2) fz_sort(w->cuts, ncuts);
        for (c = 0; c + 1 < ncuts; c++) {
            double x0 = w->cuts[c], x1 = w->cuts[c + 1], mid;
            const double *best = w->lines[0];
            if (x1 <= x0) continue;
            mid = 0.5 * (x0 + x1);
            for (k = 1; k < s->n; k++)
                if (fz_line_at(w->lines[k], a, b, mid) > fz_line_at(best, a, b, mid)) best = w->lines[k];
            if (!fz_visit_piece(vis, x0, x1, fmax(fz_line_at(best, a, b, x0), 0.0),
                                fmax(fz_line_at(best, a, b, x1), 0.0)))
                return;
        }
    }
}

static inline void fz_breakpoints(const fz_set *s, fz_scratch *w) {
    int k, i, np = 2;
    w->points[0] = s->lo;
    w->points[1] = s->hi;
    for (k = 0; k < s->n; k++) {
        const fz_term *tm = &FZ_TERMS[s->e[k].term];
        const double *p = &FZ_PARAMS[tm->p];
        int sh = tm->shape;
        for (i = 0; i < tm->np; i += (sh == 4 ? 2 : 1))
            if (p[i] > s->lo && p[i] < s->hi) w->points[np++] = p[i];
        if ((sh <= 4) && (s->e[k].imp < 0 || s->e[k].imp == 0)) {
            double level = s->e[k].deg / tm->h, seg[8][4];
            int nseg = 0, q;
            if (sh == 0) {
                seg[0][0] = p[0]; seg[0][1] = 0.0; seg[0][2] = p[1]; seg[0][3] = 1.0;
                seg[1][0] = p[1]; seg[1][1] = 1.0; seg[1][2] = p[2]; seg[1][3] = 0.0;
                nseg = 2;
            } else if (sh == 1) {
                seg[0][0] = p[0]; seg[0][1] = 0.0; seg[0][2] = p[1]; seg[0][3] = 1.0;
                seg[1][0] = p[2]; seg[1][1] = 1.0; seg[1][2] = p[3]; seg[1][3] = 0.0;
                nseg = 2;
            } else if (sh == 3) {
                if (p[0] < p[1]) {
                    seg[0][0] = p[0]; seg[0][1] = 0.0; seg[0][2] = p[1]; seg[0][3] = 1.0;
                } else {
                    seg[0][0] = p[1]; seg[0][1] = 1.0; seg[0][2] = p[0]; seg[0][3] = 0.0;
                }
                nseg = 1;
            }
            for (q = 0; q < nseg; q++) {
                double x0 = seg[q][0], y0 = seg[q][1], x1 = seg[q][2], y1 = seg[q][3];
                if ((y0 - level) * (y1 - level) < 0.0 && x1 > x0) {
                    double x = x0 + (level - y0) * (x1 - x0) / (y1 - y0);
                    if (x > s->lo && x < s->hi) w->points[np++] = x;
                }
            }
            if (sh == 4) {
                for (i = 0; i + 1 < tm->np / 2; i++) {
                    double x0 = p[2 * i], y0 = p[2 * i + 1], x1 = p[2 * i + 2], y1 = p[2 * i + 3];
                    if ((y0 - level) * (y1 - level) < 0.0 && x1 > x0) {
                        double x = x0 + (level - y0) * (x1 - x0) / (y1 - y0);
                        if (x > s->lo && x < s->hi) w->points[np++] = x;
                    }
                }
            }
        }
    }
    fz_sort(w->points, np);
    w->npoints = fz_dedup(w->points, np);
}

static const double FZ_XK[8] = {
    0.991455371120812639206854697526329, 0.949107912342758524526189684047851,
    0.864864423359769072789712788640926, 0.741531185599394439863864773280788,
    0.586087235467691130294144845693013, 0.405845151377397166906606412076961,
    0.207784955007898467600689403773245, 0.000000000000000000000000000000000};
static const double FZ_WK[8] = {
    0.022935322010529224963732008058970, 0.063092092629978553290700663189204,
    0.104790010322250183839876322541518, 0.140653259715525918745189590510238,
    0.169004726639267902826583426598550, 0.190350578064785409913256402421014,
    0.204432940075298892414161999234649, 0.209482141084727828012999174891714};
static const double FZ_WG[4] = {
    0.129484966168869693270611432679082, 0.279705391489276667901467771423780,
    0.381830050505118944950369775488975, 0.417959183673469387755102040816327};

static inline void fz_gk15(const fz_set *s, double a, double b, double *r) {
    double c = 0.5 * (a + b), h = 0.5 * (b - a);
    double k0 = 0.0, k1 = 0.0, g0 = 0.0, g1 = 0.0, top = 0.0;
    int i, j;
    for (i = 0; i < 8; i++) {
        double x = FZ_XK[i], w = FZ_WK[i], pts[2];
        int n = x == 0.0 ? 1 : 2;
        pts[0] = c - h * x;
        pts[1] = c + h * x;
        for (j = 0; j < n; j++) {
            double p = pts[j], y = fz_set_mu(s, p);
            top = fmax(top, fabs(y));
            k0 += w * y;
            k1 += w * y * p;
            if (i % 2 == 1) {
                double wg = FZ_WG[i / 2];
                g0 += wg * y;
                g1 += wg * y * p;
            }
        }
    }
    r[0] = k0 * h; r[1] = k1 * h; r[2] = g0 * h; r[3] = g1 * h; r[4] = top;
}

static inline void fz_gk_adaptive(const fz_set *s, double a, double b, int depth,
                                  unsigned long *budget, double *m0, double *m1) {
    double r[5], x_scale, err, allowed, m, l0, l1, r0, r1;
    fz_gk15(s, a, b, r);
    x_scale = fmax(fmax(fabs(a), fabs(b)), 1.0);
    err = fmax(fabs(r[0] - r[2]), fabs(r[1] - r[3]) / x_scale);
    allowed = 1e-13 * fmax(fmax(fabs(b - a), 1e-300), 1e-3 * fabs(r[0])) * fmax(r[4], 1.0);
    if (depth == 0 || *budget == 0 || fz_nan(err) || err <= allowed) {
        *m0 = r[0];
        *m1 = r[1];
        return;
    }
    *budget -= 1;
    m = 0.5 * (a + b);
    fz_gk_adaptive(s, a, m, depth - 1, budget, &l0, &l1);
    fz_gk_adaptive(s, m, b, depth - 1, budget, &r0, &r1);
    *m0 = l0 + r0;
    *m1 = l1 + r1;
}

static inline void fz_quadrature(const fz_set *s, double a, double b, double *m0, double *m1) {
    double cells = fz_clamp(ceil(((b - a) / (s->hi - s->lo)) * 256.0), 1.0, 256.0);
    int n = (int)cells, i;
    double h = (b - a) / cells;
    unsigned long budget = 65536UL;
    *m0 = 0.0;
    *m1 = 0.0;
    for (i = 0; i < n; i++) {
        double x0 = a + (double)i * h, x1 = i + 1 == n ? b : a + (double)(i + 1) * h, p, q;
        fz_gk_adaptive(s, x0, x1, 40, &budget, &p, &q);
        *m0 += p;
        *m1 += q;
    }
}

/* The moments of one entry's implied polyline, when it has one that is not below 0. */
static inline int fz_single_moments(const fz_set *s, const fz_ent *e, double *area,
                                    double *first) {
    const fz_term *tm = &FZ_TERMS[e->term];
    double d = e->deg;
    int i, product;
    if (tm->poly < 0) return 0;
    if (e->imp == 1) product = 1;
    else if (e->imp < 0 || e->imp == 0) product = 0;
    else return 0;
    if (tm->npoly == 0 || !(d >= 0.0 && d < INFINITY && d > -INFINITY)) return 0;
    for (i = 0; i < tm->npoly; i++)
        if (FZ_POLY[tm->poly + i][1] < 0.0 || fz_nan(FZ_POLY[tm->poly + i][1])) return 0;
    fz_clipped_moments(tm->poly, tm->npoly, d, product, s->lo, s->hi, area, first);
    return 1;
}

static inline void fz_moments(const fz_set *s, fz_scratch *w, double *area, double *first) {
    *area = 0.0;
    *first = 0.0;
    if (fz_piecewise_linear(s)) {
        fz_visit v;
        if (s->n == 1 && fz_single_moments(s, &s->e[0], area, first)) return;
        v.mode = 0; v.area = 0.0; v.first = 0.0; v.half = 0.0; v.acc = 0.0; v.result = 0.0;
        fz_linear_pieces(s, w, &v);
        *area = v.area;
        *first = v.first;
    } else {
        int i;
        fz_breakpoints(s, w);
        for (i = 0; i + 1 < w->npoints; i++) {
            double m0, m1;
            fz_quadrature(s, w->points[i], w->points[i + 1], &m0, &m1);
            *area += m0;
            *first += m1;
        }
    }
}

static inline double fz_exact_bisector(const fz_set *s, fz_scratch *w) {
    double area, first, half, acc = 0.0, result = NAN;
    fz_moments(s, w, &area, &first);
    if (fz_nan(area) || area <= 0.0) return NAN;
    half = 0.5 * area;
    if (fz_piecewise_linear(s)) {
        fz_visit v;
        v.mode = 1; v.area = 0.0; v.first = 0.0; v.half = half; v.acc = 0.0; v.result = NAN;
        fz_linear_pieces(s, w, &v);
        return v.result;
    } else {
        int i, it;
        fz_breakpoints(s, w);
        for (i = 0; i + 1 < w->npoints; i++) {
            double a = w->points[i], b = w->points[i + 1], piece, q, lo, hi;
            fz_quadrature(s, a, b, &piece, &q);
            if (acc + piece < half) {
                acc += piece;
                continue;
            }
            lo = a;
            hi = b;
            for (it = 0; it < 200; it++) {
                double mid = 0.5 * (lo + hi), m0, m1;
                if (mid <= lo || mid >= hi) break;
                fz_quadrature(s, a, mid, &m0, &m1);
                if (acc + m0 < half) lo = mid;
                else hi = mid;
            }
            result = 0.5 * (lo + hi);
            break;
        }
    }
    return result;
}

/* The general defuzzification of an integral defuzzifier (codes: 0 centroid, 1 bisector,
   2 mean, 3 smallest, 4 largest of maximum; res 0: exact). */
static inline double fz_defuzzify(const fz_set *s, int kind, int res) {
    fz_scratch w;
    double area, first;
    if (!(s->lo + s->hi < INFINITY && s->lo + s->hi > -INFINITY)) return NAN;
    switch (kind) {
    case 0:
        if (res > 0) return fz_sampled_centroid(s, res);
        fz_moments(s, &w, &area, &first);
        return first / area;
    case 1:
        if (res > 0) return fz_sampled_bisector(s, res);
        return fz_exact_bisector(s, &w);
    default: return fz_maxima(s, kind, res > 0 ? res : 100, 0, 0);
    }
}

/* A tabulated output's defuzzification: the aggregate at its sample points. */
static inline double fz_tabulated(const fz_set *s, const fz_out *o, int kind, int res) {
    double agg[FZ_MAX_SAMPLES];
    int n = o->t_n, from, to, k, i, sn = s->agg < 0 ? 0 : s->agg, general = 0;
    const double *xs;
    /* A degree outside (0, 1] can add to samples outside its term's support. */
    for (k = 0; k < s->n; k++)
        if (!(s->e[k].deg > 0.0 && s->e[k].deg <= 1.0)) general = 1;
    if (general) {
        from = 0;
        to = n;
    } else if (kind == 0) {
        from = n;
        to = 0;
        for (k = 0; k < s->n; k++) {
            const int *sp = FZ_SUPPORTS[o->t_supports + s->e[k].term - o->first];
            if (sp[0] < from) from = sp[0];
            if (sp[1] > to) to = sp[1];
        }
    } else {
        from = 0;
        to = n;
    }
    if (to < from) to = from;
    for (i = 0; i < to - from; i++) agg[i] = 0.0;
    xs = &FZ_SAMPLES[o->t_start + from];
    for (k = 0; k < s->n; k++) {
        const fz_ent *e = &s->e[k];
        int tk = e->term - o->first, imp = e->imp < 0 ? 0 : e->imp;
        const int *sp = FZ_SUPPORTS[o->t_supports + tk];
        int first = general ? 0 : sp[0], last = general ? n : sp[1];
        int f = first > from ? first : from;
        int l = last < to ? last : to;
        const double *row;
        double dg = e->deg, *a;
        if (l < first) l = first;
        if (l < f) l = f;
        row = &FZ_SAMPLES[o->t_start + (1 + tk) * n + f];
        a = &agg[f - from];
        if (!general && sn == 0 && imp == 0) {
            for (i = 0; i < l - f; i++) {
                double m = row[i], v = m < dg ? m : dg;
                a[i] = v > a[i] ? v : a[i];
            }
        } else if (!general && sn == 0 && imp == 1) {
            for (i = 0; i < l - f; i++) {
                double v = row[i] * dg;
                a[i] = v > a[i] ? v : a[i];
            }
        } else {
            for (i = 0; i < l - f; i++)
                a[i] = fz_snorm(sn, a[i], fz_tnorm(imp, row[i], dg, s->t), s->t);
        }
    }
    if (kind == 0) {
        double ar[4] = {0.0, 0.0, 0.0, 0.0}, xc[4] = {0.0, 0.0, 0.0, 0.0};
        int m = to - from, tail = m - m % 4, j;
        for (i = 0; i < tail; i += 4) {
            for (j = 0; j < 4; j++) {
                xc[j] += agg[i + j] * xs[i + j];
                ar[j] += agg[i + j];
            }
        }
        for (i = tail; i < m; i++) {
            xc[0] += agg[i] * xs[i];
            ar[0] += agg[i];
        }
        return ((xc[0] + xc[1]) + (xc[2] + xc[3])) / ((ar[0] + ar[1]) + (ar[2] + ar[3]));
    }
    if (kind >= 2) return fz_maxima(s, kind, to - from, xs, agg);
    return fz_defuzzify(s, kind, res);
}

static inline int fz_count_below(const fz_mterm *t, double d) {
    int level, j;
    if (d >= t->max) return d > t->max ? t->len : t->below_max;
    level = (int)(unsigned int)(d * t->scale);
    if (level > t->len - 1) level = t->len - 1;
    j = FZ_LEVELS[t->levels + level];
    while (FZ_MROWS[t->rows + j].value < d) j++;
    return j;
}

static inline void fz_clipped_sums(const fz_mterm *t, double d, double *sum, double *moment) {
    int j = fz_count_below(t, d);
    const fz_mrow *r = &FZ_MROWS[t->rows + j];
    *sum = r->sum + d * (double)(t->len - j);
    *moment = r->moment + d * r->rest_x;
}

static inline int fz_closed_degree(double d) { return d > 0.0 && d < INFINITY; }

static inline double fz_cimplied(double y, double d, int product) {
    if (product) return y * d;
    return y < d ? y : d;
}

static inline int fz_popcount(uint64_t x) {
    int c = 0;
    while (x) { x &= x - 1; c++; }
    return c;
}

static inline int fz_ctz(uint64_t x) {
    int c = 0;
    while (!(x & 1u)) { x >>= 1; c++; }
    return c;
}

/* A tabulated centroid in closed form (dense entries: degrees per term, live bits);
   0 where it does not apply. */
static inline int fz_closed_centroid(const fz_out *o, const double *deg, uint64_t live,
                                     int product, double *out) {
    double area = 0.0, first = 0.0, over = 0.0, over_x = 0.0;
    int n = o->t_n, r, i;
    uint64_t bits = live;
    const double *xs = &FZ_SAMPLES[o->t_start];
    while (bits) {
        int k = fz_ctz(bits);
        double d = deg[k];
        const fz_mterm *t = &FZ_MTERMS[o->t_mterms + k];
        bits &= bits - 1;
        if (!fz_closed_degree(d)) return 0;
        if (product) {
            const fz_mrow *rw = &FZ_MROWS[t->rows + t->len];
            area += d * rw->sum;
            first += d * rw->moment;
        } else {
            double sm, mm;
            fz_clipped_sums(t, d, &sm, &mm);
            area += sm;
            first += mm;
        }
    }
    if (live & (live - 1)) {
        for (r = o->t_ov0; r < o->t_ov1; r++) {
            const fz_overlap *ov = &FZ_OVERLAPS[r];
            uint64_t both = ov->mask & live, rest;
            int p = ov->first, q = ov->last, k1;
            if (fz_popcount(both) < 2) continue;
            k1 = fz_ctz(both);
            rest = both & (both - 1);
            if (fz_popcount(rest) == 1) {
                int k2 = fz_ctz(rest), pi, found = -1;
                double d1 = deg[k1], d2 = deg[k2];
                const double *y1 = &FZ_SAMPLES[o->t_start + (1 + k1) * n];
                const double *y2 = &FZ_SAMPLES[o->t_start + (1 + k2) * n];
                if (!product) {
                    for (pi = ov->p0; pi < ov->p1; pi++)
                        if (FZ_SPAIRS[pi].mask == both) { found = pi; break; }
                }
                if (found >= 0) {
                    double sm, mm;
                    fz_clipped_sums(&FZ_MTERMS[FZ_SPAIRS[found].term], d1 < d2 ? d1 : d2, &sm, &mm);
                    over += sm;
                    over_x += mm;
                    continue;
                }
                for (i = p; i < q; i++) {
                    double a = fz_cimplied(y1[i], d1, product), b = fz_cimplied(y2[i], d2, product);
                    double extra = a < b ? a : b;
                    over += extra;
                    over_x += xs[i] * extra;
                }
            } else {
                for (i = p; i < q; i++) {
                    double sum = 0.0, mx = 0.0;
                    uint64_t b2 = both;
                    while (b2) {
                        int k = fz_ctz(b2);
                        double v;
                        b2 &= b2 - 1;
                        v = fz_cimplied(FZ_SAMPLES[o->t_start + (1 + k) * n + i], deg[k], product);
                        sum += v;
                        mx = fmax(mx, v);
                    }
                    over += sum - mx;
                    over_x += xs[i] * (sum - mx);
                }
            }
        }
    }
    *out = (first - over_x) / (area - over);
    return 1;
}

/* An exact centroid from its terms' pairs (dense entries); 0 where it does not apply. */
static inline int fz_pair_centroid(const fz_out *o, const double *deg, uint64_t live,
                                   double *out) {
    int single = (live & (live - 1)) == 0, r;
    double area = 0.0, first = 0.0;
    uint64_t bits = live;
    if (!single) {
        for (r = o->tr0; r < o->tr1; r++)
            if ((live | ~FZ_TRIPLES[r]) == ~(uint64_t)0) return 0;
    }
    while (bits) {
        int k = fz_ctz(bits);
        double d = deg[k], a, f;
        const fz_term *tm = &FZ_TERMS[o->first + k];
        bits &= bits - 1;
        if (!fz_closed_degree(d)) return 0;
        if (tm->poly < 0) return 0;
        fz_moments_at(tm->poly, tm->npoly, d, FZ_UNCLIPPED[o->u0 + k], o->lo, o->hi, &a, &f);
        area += a;
        first += f;
    }
    if (!single) {
        for (r = o->p0; r < o->p1; r++) {
            const fz_tpair *p = &FZ_TPAIRS[r];
            int k1, k2;
            double d1, d2, a, f;
            if ((p->mask & live) != p->mask) continue;
            k1 = fz_ctz(p->mask);
            k2 = 63;
            while (!((p->mask >> k2) & 1u)) k2--;
            d1 = deg[k1];
            d2 = deg[k2];
            fz_moments_at(p->poly, p->npoly, fmin(d1, d2), p->unclipped, o->lo, o->hi, &a, &f);
            area -= a;
            first -= f;
        }
    }
    *out = first / area;
    return 1;
}

/* Output o's tables (which keeps `FZ_OUTS` used where no output reads it). */
static inline const fz_out *fz_out_of(int o) { return &FZ_OUTS[o]; }
/* Adds degree d of term t under implication imp to a merging output's entries: the
   highest degree per term and implication. */
static inline void fz_add_merged(fz_ent *e, int *n, int t, int imp, double d) {
    int k;
    for (k = 0; k < *n; k++) {
        if (e[k].term == t && e[k].imp == imp) {
            e[k].deg = fz_max(e[k].deg, d);
            return;
        }
    }
    e[*n].term = t;
    e[*n].imp = imp;
    e[*n].comp = 0;
    e[*n].deg = d;
    *n += 1;
}

/* libstdc++'s priority_queue, so that ties pop in fuzzylite's order. */
static inline int fz_heap_less(const double *deg, int highest, int a, int b) {
    return highest ? deg[a] < deg[b] : deg[a] > deg[b];
}
static inline void fz_sift_up(int *h, int hole, int v, const double *deg, int highest) {
    while (hole > 0) {
        int parent = (hole - 1) / 2;
        if (fz_heap_less(deg, highest, h[parent], v)) {
            h[hole] = h[parent];
            hole = parent;
        } else {
            break;
        }
    }
    h[hole] = v;
}
static inline void fz_heap_push(int *h, int *n, int v, const double *deg, int highest) {
    h[*n] = v;
    *n += 1;
    fz_sift_up(h, *n - 1, v, deg, highest);
}
static inline int fz_heap_pop(int *h, int *n, const double *deg, int highest) {
    int top = h[0], len = *n;
    if (len > 1) {
        int v = h[len - 1], m = len - 1, hole = 0, child = 0;
        h[len - 1] = h[0];
        while (m > 0 && child < (m - 1) / 2) {
            child = 2 * (child + 1);
            if (fz_heap_less(deg, highest, h[child], h[child - 1])) child--;
            h[hole] = h[child];
            hole = child;
        }
        if (m % 2 == 0 && m >= 2 && child == (m - 2) / 2) {
            child = 2 * (child + 1);
            h[hole] = h[child - 1];
            hole = child - 1;
        }
        fz_sift_up(h, hole, v, deg, highest);
    }
    *n = len - 1;
    return top;
}

static inline double fz_asinh(double x) {
    double ax = fabs(x), ix = 1.0 / ax;
    return copysign(log1p(ax + ax / (hypot(1.0, ix) + ix)), x);
}
static inline double fz_acosh(double x) {
    return x < 1.0 ? NAN : log(x + sqrt(x + 1.0) * sqrt(x - 1.0));
}
static inline double fz_atanh(double x) { return 0.5 * log1p((2.0 * x) / (1.0 - x)); }
