/*
 * test_util.h -- shared helpers for the cmocka tests.
 * cmocka 1.1's assert_float_equal works in float; physics needs doubles.
 */
#ifndef WS_TEST_UTIL_H
#define WS_TEST_UTIL_H

#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <cmocka.h>

#include "windshear.h"

/* |actual - expected| <= abs_tol + rel_tol * |expected| */
#define ws_assert_near(actual, expected, abs_tol, rel_tol)                   \
    do {                                                                     \
        double a_ = (actual), e_ = (expected);                               \
        double tol_ = (abs_tol) + (rel_tol) * fabs(e_);                      \
        if (!(fabs(a_ - e_) <= tol_))                                        \
            fail_msg("%s = %.17g, expected %.17g (tol %.3g)", #actual, a_,   \
                     e_, tol_);                                              \
    } while (0)

/* Write text to path (the test fails if it cannot), and: is path's whole
 * content text (at most 63 bytes)?  For the writers' and tools' file
 * tests. */
static inline void ws_test_put_text(const char *path, const char *text)
{
    FILE *f = fopen(path, "w");
    assert_non_null(f);
    fputs(text, f);
    assert_int_equal(fclose(f), 0);
}

static inline int ws_test_has_text(const char *path, const char *text)
{
    char buf[64] = {0};
    FILE *f = fopen(path, "r");
    size_t n;
    if (!f)
        return 0;
    n = fread(buf, 1, sizeof buf - 1, f);
    fclose(f);
    buf[n] = '\0';
    return strcmp(buf, text) == 0;
}

/* The whole file, malloc'ed and NUL-terminated (NULL if unreadable);
 * *len its size.  Static inline: unused in most test programs. */
static inline char *ws_test_slurp(const char *path, size_t *len)
{
    FILE *f = fopen(path, "rb");
    char *buf = NULL;
    long n;
    if (!f)
        return NULL;
    if (fseek(f, 0, SEEK_END) == 0 && (n = ftell(f)) >= 0 &&
        fseek(f, 0, SEEK_SET) == 0 && (buf = malloc((size_t)n + 1)) != NULL) {
        if (fread(buf, 1, (size_t)n, f) != (size_t)n) {
            free(buf);
            buf = NULL;
        } else {
            buf[n] = '\0';
            *len = (size_t)n;
        }
    }
    fclose(f);
    return buf;
}

/* A failing constructor returns `code` and sets its handle output to NULL
 * (doc/api.md, conventions).  `out` is set to a non-NULL sentinel first,
 * so the assertion can fail. */
#define ws_expect_null_out(out, call, code)                                  \
    do {                                                                     \
        (out) = (void *)&(out);                                              \
        assert_int_equal((call), (code));                                    \
        assert_null(out);                                                    \
    } while (0)

#define ws_assert_ok(expr)                                                   \
    do {                                                                     \
        ws_status rc_ = (expr);                                              \
        if (rc_ != WS_OK)                                                    \
            fail_msg("%s returned %d (%s)", #expr, (int)rc_,                 \
                     ws_strerror(rc_));                                      \
    } while (0)

#endif
