/* The evaluator's arithmetic, operation for operation as fzc's (src/fuzzy, src/eval). */

static inline int fz_nan(double x) { return x != x; }

/* fuzzylite's NaN-ignoring minimum and maximum. */
static inline double fz_min(double a, double b) {
    double m = a < b ? a : b;
    return fz_nan(b) ? a : m;
}
static inline double fz_max(double a, double b) {
    double m = a > b ? a : b;
    return fz_nan(b) ? a : m;
}

/* Tolerant comparisons. */
static inline int fz_eq(double t, double a, double b) {
    return a == b || fabs(a - b) < t || (fz_nan(a) && fz_nan(b));
}
static inline int fz_lt(double t, double a, double b) { return !fz_eq(t, a, b) && a < b; }
static inline int fz_gt(double t, double a, double b) { return !fz_eq(t, a, b) && a > b; }
static inline int fz_le(double t, double a, double b) { return fz_eq(t, a, b) || a < b; }
static inline int fz_ge(double t, double a, double b) { return fz_eq(t, a, b) || a > b; }
static inline int fz_positive(double t, double x) { return (x > 0.0) & (x >= t); }
static inline int fz_open(double v) { return v > 0.0 || fz_nan(v); }
static inline double fz_sq(double v) { return v * v; }
static inline double fz_clamp(double x, double lo, double hi) {
    if (x < lo) return lo;
    if (x > hi) return hi;
    return x;
}
static inline double fz_bound(double x, double lo, double hi) {
    if (x > hi) return hi;
    if (x < lo) return lo;
    return x;
}

static inline double fz_tnorm(int n, double a, double b, double t) {
    switch (n) {
    case 0: return fz_min(a, b);
    case 1: return a * b;
    case 2: return fz_max(0.0, a + b - 1.0);
    case 3: return fz_eq(t, fz_max(a, b), 1.0) ? fz_min(a, b) : 0.0;
    case 4: return (a * b) / (2.0 - (a + b - a * b));
    case 5: return fz_eq(t, a + b, 0.0) ? 0.0 : (a * b) / (a + b - a * b);
    default: return fz_gt(t, a + b, 1.0) ? fz_min(a, b) : 0.0;
    }
}

static inline double fz_snorm(int n, double a, double b, double t) {
    switch (n) {
    case 0: return fz_max(a, b);
    case 1: return a + b - (a * b);
    case 2: return fz_min(1.0, a + b);
    case 3: return fz_eq(t, fz_min(a, b), 0.0) ? fz_max(a, b) : 1.0;
    case 4: return (a + b) / (1.0 + a * b);
    case 5: return fz_eq(t, a * b, 1.0) ? 1.0 : (a + b - 2.0 * a * b) / (1.0 - a * b);
    case 6: return fz_lt(t, a + b, 1.0) ? fz_max(a, b) : 1.0;
    case 7: return (a + b) / fz_max(1.0, a + b);
    default: return a + b;
    }
}

static inline double fz_hedge(int h, double x, double t) {
    switch (h) {
    case 0: return 1.0 - x;
    case 1: return x * x;
    case 2: return sqrt(x);
    case 3: return fz_le(t, x, 0.5) ? 2.0 * x * x : 1.0 - 2.0 * (1.0 - x) * (1.0 - x);
    case 4: return fz_le(t, x, 0.5) ? sqrt(0.5 * x) : 1.0 - sqrt(0.5 * (1.0 - x));
    default: return 1.0;
    }
}

static inline double fz_discrete(const double *p, int np, double h, double x, double t) {
    int n = np / 2, lb = n - 1, ub = n - 1, i;
    double xa, ya, xb, yb;
    if (n == 0) return NAN;
    if (fz_le(t, x, p[0])) return h * p[1];
    if (fz_ge(t, x, p[2 * (n - 1)])) return h * p[2 * (n - 1) + 1];
    for (i = 0; i < n; i++) {
        if (p[2 * i] >= x || fz_nan(p[2 * i])) { lb = i; break; }
    }
    if (fz_eq(t, x, p[2 * lb])) return h * p[2 * lb + 1];
    for (i = 0; i < n; i++) {
        if (p[2 * i] > x) { ub = i; break; }
    }
    xa = p[2 * (lb - 1)]; ya = p[2 * (lb - 1) + 1];
    xb = p[2 * ub]; yb = p[2 * ub + 1];
    return h * ((yb - ya) / (xb - xa) * (x - xa) + ya);
}

/* The membership of x in a parametric shape (shape codes as fzc's ShapeKind). */
static inline double fz_mf(int shape, const double *p, int np, double h, double x, double t) {
    if (fz_nan(x)) return NAN;
    switch (shape) {
    case 0: {
        double a = p[0], b = p[1], c = p[2];
        if (fz_lt(t, x, a) || fz_gt(t, x, c)) return h * 0.0;
        if (fz_eq(t, x, b)) return h * 1.0;
        if (fz_lt(t, x, b)) return a == -INFINITY ? h * 1.0 : h * (x - a) / (b - a);
        return c == INFINITY ? h * 1.0 : h * (c - x) / (c - b);
    }
    case 1: {
        double a = p[0], b = p[1], c = p[2], d = p[3];
        if (fz_lt(t, x, a) || fz_gt(t, x, d)) return h * 0.0;
        if (fz_lt(t, x, b)) return a == -INFINITY ? h * 1.0 : h * fz_min(1.0, (x - a) / (b - a));
        if (fz_le(t, x, c)) return h * 1.0;
        if (fz_lt(t, x, d)) return d == INFINITY ? h * 1.0 : h * (d - x) / (d - c);
        return d == INFINITY ? h * 1.0 : h * 0.0;
    }
    case 2: return fz_ge(t, x, p[0]) && fz_le(t, x, p[1]) ? h * 1.0 : h * 0.0;
    case 3: {
        double s = p[0], e = p[1];
        if (fz_eq(t, s, e)) return h * 0.0;
        if (fz_lt(t, s, e)) {
            if (fz_le(t, x, s)) return h * 0.0;
            if (fz_ge(t, x, e)) return h * 1.0;
            return h * (x - s) / (e - s);
        }
        if (fz_ge(t, x, s)) return h * 0.0;
        if (fz_le(t, x, e)) return h * 1.0;
        return h * (s - x) / (s - e);
    }
    case 4: return fz_discrete(p, np, h, x, t);
    case 5: return h * exp((-(x - p[0]) * (x - p[0])) / (2.0 * p[1] * p[1]));
    case 6: {
        double a = 1.0, b = 1.0;
        if (fz_lt(t, x, p[0])) a = exp((-(x - p[0]) * (x - p[0])) / (2.0 * p[1] * p[1]));
        if (fz_gt(t, x, p[2])) b = exp((-(x - p[2]) * (x - p[2])) / (2.0 * p[3] * p[3]));
        return h * a * b;
    }
    case 7: return h * (1.0 / (1.0 + pow(fabs((x - p[0]) / p[1]), 2.0 * p[2])));
    case 8: {
        double bl = p[0], tl = p[1], tr = p[2], br = p[3], s, z;
        if (fz_le(t, x, bl)) s = 0.0;
        else if (fz_le(t, x, 0.5 * (bl + tl))) s = 2.0 * fz_sq((x - bl) / (tl - bl));
        else if (fz_lt(t, x, tl)) s = 1.0 - 2.0 * fz_sq((x - tl) / (tl - bl));
        else s = 1.0;
        if (fz_le(t, x, tr)) z = 1.0;
        else if (fz_le(t, x, 0.5 * (tr + br))) z = 1.0 - 2.0 * fz_sq((x - tr) / (br - tr));
        else if (fz_lt(t, x, br)) z = 2.0 * fz_sq((x - br) / (br - tr));
        else z = 0.0;
        return h * s * z;
    }
    case 9: {
        double s = p[0], e = p[1];
        if (fz_le(t, x, s)) return h * 0.0;
        if (fz_le(t, x, 0.5 * (s + e))) return h * (2.0 * fz_sq((x - s) / (e - s)));
        if (fz_lt(t, x, e)) return h * (1.0 - 2.0 * fz_sq((x - e) / (e - s)));
        return h * 1.0;
    }
    case 10: {
        double s = p[0], e = p[1];
        if (fz_le(t, x, s)) return h * 1.0;
        if (fz_le(t, x, 0.5 * (s + e))) return h * (1.0 - 2.0 * fz_sq((x - s) / (e - s)));
        if (fz_lt(t, x, e)) return h * (2.0 * fz_sq((x - e) / (e - s)));
        return h * 0.0;
    }
    case 11: return h * 1.0 / (1.0 + exp(-p[1] * (x - p[0])));
    case 12: {
        double a = 1.0 / (1.0 + exp(-p[1] * (x - p[0])));
        double b = 1.0 / (1.0 + exp(-p[2] * (x - p[3])));
        return h * fabs(a - b);
    }
    case 13: {
        double a = 1.0 + exp(-p[1] * (x - p[0]));
        double b = 1.0 + exp(-p[2] * (x - p[3]));
        /* MATLAB's psigmf multiplies the two sigmoids. */
        if (FZ_MATLAB) return h * ((1.0 / a) * (1.0 / b));
        return h * 1.0 / (a * b);
    }
    case 14: {
        double c = p[0], w = p[1];
        if (fz_lt(t, x, c - 0.5 * w) || fz_gt(t, x, c + 0.5 * w)) return h * 0.0;
        return h * (0.5 * (1.0 + cos(2.0 / w * (4.0 * atan(1.0)) * (x - c))));
    }
    case 15: {
        double i = p[0], e = p[1];
        if (fz_le(t, i, e)) return fz_lt(t, x, e) ? h * (e - i) / (2.0 * e - i - x) : h * 1.0;
        return fz_gt(t, x, e) ? h * (i - e) / (i - 2.0 * e + x) : h * 1.0;
    }
    case 16: return h * exp(-fabs(10.0 / p[1] * (x - p[0])));
    case 17: {
        double s = p[0], d = p[1];
        return (d > s && fz_ge(t, x, s)) || (d < s && fz_le(t, x, s)) ? h * 1.0 : h * 0.0;
    }
    case 18: return p[0];
    default: return NAN;
    }
}

/* The inverse a weighted defuzzifier uses for a monotonic term (Tsukamoto). */
static inline double fz_tsukamoto(int shape, const double *p, int np, double h, double w,
                                  double lo, double hi, double t) {
    switch (shape) {
    case 3: return (p[1] - p[0]) / (1.0 - 0.0) * (w - 0.0) + p[0];
    case 9:
    case 10: {
        double s = p[0], e = p[1], d = e - s, a, b, ea, eb;
        if (shape == 9) {
            a = s + sqrt(0.5 * w * d * d);
            b = e + sqrt(-0.5 * (w - 1.0) * d * d);
        } else {
            a = s + sqrt(-0.5 * (w - 1.0) * d * d);
            b = e + sqrt(0.5 * w * d * d);
        }
        ea = fabs(w - fz_mf(shape, p, np, h, a, t));
        eb = fabs(w - fz_mf(shape, p, np, h, b, t));
        return ea < eb ? a : b;
    }
    case 11: {
        double i = p[0], slope = p[1];
        if (fz_eq(t, w, 1.0)) return fz_ge(t, slope, 0.0) ? hi : lo;
        if (fz_eq(t, w, 0.0)) return fz_ge(t, slope, 0.0) ? lo : hi;
        return i + log(1.0 / w - 1.0) / (-slope);
    }
    case 15: return (p[0] - p[1]) / fz_mf(shape, p, np, h, w, t) + 2.0 * p[1] - p[0];
    default: return fz_mf(shape, p, np, h, w, t);
    }
}

/* Polylines: a piece's moments, and a polyline's moments clipped at a degree. */
static inline void fz_piece(double a, double b, double ya, double yb, double *m0, double *m1) {
    *m0 = 0.5 * (b - a) * (ya + yb);
    *m1 = (b - a) / 6.0 * (a * (2.0 * ya + yb) + b * (ya + 2.0 * yb));
}

static inline void fz_clip_piece(double a, double b, double ya, double yb, double *area,
                                 double *first) {
    if (b > a && (ya != 0.0 || yb != 0.0)) {
        double m0, m1;
        fz_piece(a, b, ya, yb, &m0, &m1);
        *area += m0;
        *first += m1;
    }
}

static inline double fz_implied_y(double y, double d, int product) {
    return product ? y * d : fmin(y, d);
}

static inline void fz_clip_any(double a, double b, double ya, double yb, double d, int product,
                               double *area, double *first) {
    if (!product && (ya - d) * (yb - d) < 0.0) {
        double x = a + (d - ya) * (b - a) / (yb - ya);
        fz_clip_piece(a, x, fz_implied_y(ya, d, 0), d, area, first);
        fz_clip_piece(x, b, d, fz_implied_y(yb, d, 0), area, first);
    } else {
        fz_clip_piece(a, b, fz_implied_y(ya, d, product), fz_implied_y(yb, d, product), area,
                      first);
    }
}

static inline double fz_at(const double *u, const double *v, double x) {
    double t = x == u[0] ? 0.0 : (x == v[0] ? 1.0 : (x - u[0]) / (v[0] - u[0]));
    return u[1] + (v[1] - u[1]) * t;
}

static inline void fz_clipped_moments(int poly, int n, double d, int product, double lo,
                                      double hi, double *area, double *first) {
    const double *f = FZ_POLY[poly], *l = FZ_POLY[poly + n - 1];
    int i;
    *area = 0.0;
    *first = 0.0;
    fz_clip_any(lo, fmin(f[0], hi), f[1], f[1], d, product, area, first);
    for (i = 0; i + 1 < n; i++) {
        const double *u = FZ_POLY[poly + i], *v = FZ_POLY[poly + i + 1];
        double a = fmax(u[0], lo), b = fmin(v[0], hi);
        if (b <= a) continue;
        fz_clip_any(a, b, fz_at(u, v, a), fz_at(u, v, b), d, product, area, first);
    }
    fz_clip_any(fmax(l[0], lo), hi, l[1], l[1], d, product, area, first);
}

static inline void fz_moments_at(int poly, int n, double d, const double *full, double lo,
                                 double hi, double *area, double *first) {
    if (d >= full[0]) {
        *area = full[1];
        *first = full[2];
    } else {
        fz_clipped_moments(poly, n, d, 0, lo, hi, area, first);
    }
}

