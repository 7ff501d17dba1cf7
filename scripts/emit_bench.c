/* Times an engine emitted by `fzc emit --to c` (prefix `engine`) on rows of inputs, as
   `fzc bench` times the evaluator: every row in order on one state, many passes, the
   median pass. Usage: emit_bench DATA (rows of ENGINE_INPUTS numbers). */
#define _POSIX_C_SOURCE 199309L
#include <stdio.h>
#include <stdlib.h>
#include <time.h>
#include "engine.h"

static double now(void) {
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec * 1e9 + (double)t.tv_nsec;
}

static int cmp(const void *a, const void *b) {
    double x = *(const double *)a, y = *(const double *)b;
    return x < y ? -1 : x > y;
}

int main(int argc, char **argv) {
    static double rows[100000][ENGINE_INPUTS > 0 ? ENGINE_INPUTS : 1];
    double out[ENGINE_OUTPUTS > 0 ? ENGINE_OUTPUTS : 1], times[21];
    volatile double sink = 0.0;
    int n = 0, i, p, reps = 1;
    engine_state s;
    FILE *f = argc > 1 ? fopen(argv[1], "r") : 0;
    if (!f) return 2;
    while (n < 100000) {
        for (i = 0; i < ENGINE_INPUTS; i++)
            if (fscanf(f, "%lf", &rows[n][i]) != 1) goto done;
        n++;
    }
done:
    if (n == 0) return 2;
    engine_init(&s);
    /* Enough repetitions that a pass takes at least 20 ms. */
    for (;;) {
        double t0 = now();
        for (p = 0; p < reps; p++)
            for (i = 0; i < n; i++) engine_eval(&s, rows[i], out), sink += out[0];
        if (now() - t0 > 2e7) break;
        reps *= 2;
    }
    for (p = 0; p < 21; p++) {
        double t0 = now();
        int r;
        for (r = 0; r < reps; r++)
            for (i = 0; i < n; i++) engine_eval(&s, rows[i], out), sink += out[0];
        times[p] = (now() - t0) / ((double)reps * n);
    }
    qsort(times, 21, sizeof times[0], cmp);
    printf("ns per evaluation: %.1f\n", times[10]);
    return 0;
}
