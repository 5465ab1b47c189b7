/*
 * The C test of the elastica C API: every entry point, through the C ABI, against values the
 * Rust API computed on the host (expected.h, bit for bit, written by
 * `cargo run -p elastica-ffi --example c_expected -- expected.h`), plus the status codes of
 * bad input (NULL, NaN, out of domain, not built, misaligned, overlapping, too long).
 *
 * Built twice by scripts/ffi.sh: with the host gcc against the host static library, and with
 * arm-none-eabi-gcc against the thumbv7em-none-eabihf one, run under QEMU mps2-an386 with
 * semihosting. Exit status 0 = pass.
 */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

#include "elastica.h"
#include "expected.h"

#ifndef FFI_TARGET
#define FFI_TARGET "host"
#endif

static unsigned long g_checks, g_failed, g_cases, g_mismatch, g_nan;

#define CHECK(cond)                                                                  \
    do {                                                                             \
        g_checks++;                                                                  \
        if (!(cond)) {                                                               \
            g_failed++;                                                              \
            if (g_failed <= 40)                                                      \
                printf("FAIL %s:%d (%s): %s\n", __FILE__, __LINE__, PREC, #cond);    \
        }                                                                            \
    } while (0)

/* The status a call must return. */
#define EXPECT(call, want) CHECK((call) == (want))
#define NP(call) EXPECT(call, ELASTICA_NULL_POINTER)

/* Outputs are prefilled with this byte; a failed call must leave them so. */
#define SENT 0xA5
static int untouched(const void *p, size_t n) {
    const unsigned char *b = (const unsigned char *)p;
    for (size_t i = 0; i < n; i++)
        if (b[i] != SENT) return 0;
    return 1;
}

/* `static To name(From x)`: the bits of x as a To (of the same size). */
#define BIT_CAST(name, To, From)  \
    static To name(From x) {      \
        To v;                     \
        memcpy(&v, &x, sizeof v); \
        return v;                 \
    }
BIT_CAST(f64_of, double, uint64_t)
BIT_CAST(bits_f64, uint64_t, double)
BIT_CAST(f32_of_word, float, uint32_t)
BIT_CAST(f32_word, uint32_t, float)
/* A pool word holds a float in its low 32 bits. */
static float f32_of(uint64_t b) { return f32_of_word((uint32_t)b); }
static uint64_t bits_f32(float v) { return f32_word(v); }

#define PASTE(a, b) a##b
#define XPASTE(a, b) PASTE(a, b)

#define T double
#define SUF _f64
#define PREC "f64"
#define V f64_of
#define B bits_f64
#define CASES CASES_F64
#define CASES_N CASES_F64_N
#define POOL POOL_F64
#include "ffi_test.inc"
#undef T
#undef SUF
#undef PREC
#undef V
#undef B
#undef CASES
#undef CASES_N
#undef POOL

#define T float
#define SUF _f32
#define PREC "f32"
#define V f32_of
#define B bits_f32
#define CASES CASES_F32
#define CASES_N CASES_F32_N
#define POOL POOL_F32
#include "ffi_test.inc"

#undef PREC
#define PREC "any"

/* Status names: every code has its own; unknown values have the fallback. */
static void status_names(void) {
    CHECK(strcmp(elastica_status_name(ELASTICA_OK), "ELASTICA_OK") == 0);
    CHECK(strcmp(elastica_status_name(ELASTICA_NOT_FINITE), "ELASTICA_NOT_FINITE") == 0);
    CHECK(strcmp(elastica_status_name(ELASTICA_BELOW_MINIMUM), "ELASTICA_BELOW_MINIMUM") == 0);
    CHECK(strcmp(elastica_status_name(ELASTICA_NON_ORTHONORMAL_FRAME),
                 "ELASTICA_NON_ORTHONORMAL_FRAME") == 0);
    CHECK(strcmp(elastica_status_name(ELASTICA_NULL_POINTER), "ELASTICA_NULL_POINTER") == 0);
    CHECK(strcmp(elastica_status_name(ELASTICA_ARRAY_TOO_LONG), "ELASTICA_ARRAY_TOO_LONG") == 0);
    CHECK(strcmp(elastica_status_name(-1), "ELASTICA_UNKNOWN_STATUS") == 0);
    CHECK(strcmp(elastica_status_name(15), "ELASTICA_UNKNOWN_STATUS") == 0);
    CHECK(ELASTICA_OK == 0);
    for (int32_t s = 0; s < 200; s++) {
        const char *n = elastica_status_name(s);
        CHECK(n != NULL && strncmp(n, "ELASTICA_", 9) == 0);
    }
}

int main(void) {
    cases_f64();
    cases_f32();
    statuses_f64();
    statuses_f32();
    status_names();
    printf("ffi C test (%s): %lu cases, %lu mismatches (%lu NaN outputs matched as NaN); "
           "%lu checks, %lu failed\n",
           FFI_TARGET, g_cases, g_mismatch, g_nan, g_checks, g_failed);
    printf("RESULT %s\n", (g_mismatch == 0 && g_failed == 0) ? "PASS" : "FAIL");
    return (g_mismatch == 0 && g_failed == 0) ? 0 : 1;
}
