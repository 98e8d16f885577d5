/* The arithmetic floor of one exact step, written as a C programmer would: out = M·[x; u] with M
 * the 20×24 matrix [Φ Γ] stored column by column, as a column-wise multiply-add (each column
 * scaled by one entry of [x; u] and added), which -O3 vectorises for baseline x86-64 without
 * reassociating any sum. Built by `cargo xtask bench` with the system's C compiler. */
#include <stddef.h>
#include <string.h>

static void step(const double *restrict m, const double *restrict xu, double *restrict out, int cols) {
    double acc[20] = {0};
    for (int j = 0; j < cols; j++) {
        const double s = xu[j];
        const double *col = m + 20 * j;
        for (int i = 0; i < 20; i++) acc[i] += col[i] * s;
    }
    memcpy(out, acc, sizeof acc);
}

/* n exact steps: x ← Φx + Γu with u held. Returns x[0] so that nothing is optimised away. */
double floor_steps(const double *m, double *x, const double *u, size_t n) {
    double xu[24];
    memcpy(xu + 20, u, 4 * sizeof(double));
    for (size_t k = 0; k < n; k++) {
        memcpy(xu, x, 20 * sizeof(double));
        step(m, xu, x, 24);
    }
    return x[0];
}

/* n evaluations of ẋ = A x (a 20×20 mat-vec), the floor of fmi2GetDerivatives. */
double floor_matvec(const double *a, const double *x, double *out, size_t n) {
    double s = 0;
    for (size_t k = 0; k < n; k++) {
        step(a, x, out, 20);
        s += out[k % 20];
    }
    return s;
}
