/* Loading the FMU's library, the same from the C hosts (host.c, host_errors.c, host3.c)
 * on every platform: dlopen on Linux (x86_64 natively, aarch64 under qemu), LoadLibrary
 * on Windows (under wine); inputs from a sin that gives the same bits everywhere; and
 * printing doubles as their exact bits, so outputs compare bit for bit across platforms
 * (printf's %a differs between C libraries). */
#ifndef RAILRIDE_TEST_LIBRARY_H
#define RAILRIDE_TEST_LIBRARY_H

#include <stdint.h>
#include <stdio.h>
#include <string.h>

#ifdef _WIN32
#include <windows.h>
typedef HMODULE library_t;
static inline library_t library_open(const char *path) {
    library_t lib = LoadLibraryA(path);
    if (!lib) {
        fprintf(stderr, "LoadLibrary(%s): error %lu\n", path, (unsigned long)GetLastError());
    }
    return lib;
}
static inline void *library_symbol(library_t lib, const char *name) {
    FARPROC proc = GetProcAddress(lib, name);
    void *sym;
    /* ISO C has no conversion between function and object pointers */
    memcpy(&sym, &proc, sizeof sym);
    return sym;
}
static inline void library_close(library_t lib) { FreeLibrary(lib); }
#else
#include <dlfcn.h>
typedef void *library_t;
static inline library_t library_open(const char *path) {
    library_t lib = dlopen(path, RTLD_NOW | RTLD_LOCAL);
    if (!lib) {
        fprintf(stderr, "dlopen: %s\n", dlerror());
    }
    return lib;
}
static inline void *library_symbol(library_t lib, const char *name) { return dlsym(lib, name); }
static inline void library_close(library_t lib) { dlclose(lib); }
#endif

/* FNV-1a over bytes, continuing from `hash` (start with FNV_OFFSET). */
#define FNV_OFFSET 0xcbf29ce484222325u
static inline uint64_t fnv1a(uint64_t hash, const void *data, size_t size) {
    const unsigned char *p = data;
    size_t i;
    for (i = 0; i < size; i++) {
        hash ^= p[i];
        hash *= 0x100000001b3u;
    }
    return hash;
}

/* 16 hex digits, without printf's platform-specific 64-bit length modifiers. */
static inline void print_hex64(uint64_t x) {
    char text[17];
    int i;
    for (i = 15; i >= 0; i--) {
        text[i] = "0123456789abcdef"[x & 0xf];
        x >>= 4;
    }
    text[16] = '\0';
    fputs(text, stdout);
}

static inline uint64_t bits_of(double x) {
    uint64_t b;
    memcpy(&b, &x, sizeof b);
    return b;
}

/* sin from + - * / only: reduction to [-pi/2, pi/2] and its Taylor polynomial to x^15
 * (error below 1e-9). The C libraries' sin differ in the last bit (glibc's x86_64 FMA
 * variant, aarch64, mingw), and the inputs must be the same bits on every platform;
 * the hosts are compiled with -ffp-contract=off, so no multiply-add is fused either. */
static inline double portable_sin(double x) {
    const double pi = 3.141592653589793, two_pi = 6.283185307179586;
    double q = x / two_pi, r, r2, term, sum;
    long long n = (long long)(q >= 0.0 ? q + 0.5 : q - 0.5);
    int i;
    r = x - two_pi * (double)n;
    if (r > pi / 2) {
        r = pi - r;
    } else if (r < -pi / 2) {
        r = -pi - r;
    }
    r2 = r * r;
    sum = r;
    term = r;
    for (i = 1; i <= 7; i++) {
        term = -term * r2 / (double)((2 * i) * (2 * i + 1));
        sum += term;
    }
    return sum;
}

/* FNV-1a of the first n_out values of n rows of row_len doubles from `first`. */
static inline uint64_t digest_rows(const double *first, int n, size_t row_len, size_t n_out) {
    uint64_t hash = FNV_OFFSET;
    int k;
    for (k = 0; k < n; k++) {
        hash = fnv1a(hash, first + (size_t)k * row_len, n_out * sizeof *first);
    }
    return hash;
}

static inline void print_digest(const char *what, uint64_t hash) {
    printf("%s ", what);
    print_hex64(hash);
    printf("\n");
}

#endif
