/* What the C hosts (host.c, host_errors.c, host_me.c for FMI 2.0; host3.c, host3_me.c for
 * FMI 3.0) share, so that each holds only its own calling sequence:
 *
 * - loading the FMU's library the same on every platform: dlopen on Linux (x86_64
 *   natively, aarch64 under qemu), LoadLibrary on Windows (under wine); LOAD_FMI2 and
 *   LOAD_FMI3 fill a host's table of function pointers from it;
 * - CHECK, which counts checks and failures, and summary(), the closing line every host
 *   test reads (`NAME: N checks, F failed`); SAME_TYPE, the compile-time check of a
 *   generated declaration against the standard's function type;
 * - the host logger of the FMI version whose header is included (fmi2Version or
 *   fmi3Version is defined), counting the lines of status Error and above;
 * - inputs from a sin that gives the same bits everywhere, and printing doubles as
 *   their exact bits or digests, so outputs compare bit for bit across platforms
 *   (printf's %a differs between C libraries).
 *
 * Each host is one translation unit: the counters below are its own. Include this after
 * the FMI headers.
 */
#ifndef RAILRIDE_TEST_COMMON_H
#define RAILRIDE_TEST_COMMON_H

#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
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

/* The host's counters: checks made, checks failed, log lines of status Error or Fatal. */
static int checks = 0;
static int failures = 0;
static int errors_logged = 0;

#define CHECK(cond, ...)                                                                   \
    do {                                                                                   \
        checks++;                                                                          \
        if (!(cond)) {                                                                     \
            failures++;                                                                    \
            fprintf(stderr, "FAILED %s:%d: ", __FILE__, __LINE__);                         \
            fprintf(stderr, __VA_ARGS__);                                                  \
            fprintf(stderr, "\n");                                                         \
        }                                                                                  \
    } while (0)

/* The generated declarations have the standard's function types (checked at compile
 * time without referencing the symbols: sizeof does not evaluate its operand). */
#define SAME_TYPE(name) (void)sizeof((name##TYPE *)0 == &name)

/* The host's closing line, which the tests read; its exit status. */
static inline int summary(const char *host) {
    printf("%s: %d checks, %d failed\n", host, checks, failures);
    return failures == 0 ? 0 : 1;
}

/* A symbol's address fits a function pointer on every platform the hosts run on. */
_Static_assert(sizeof(void *) == sizeof(void (*)(void)), "function pointers are not void *");

/* Looks `name` up in `lib` into the function pointer at `field` (of `size` bytes);
 * memcpy because ISO C has no conversion between object and function pointers. */
static inline void load_symbol(library_t lib, const char *name, void *field, size_t size) {
    void *sym = library_symbol(lib, name);
    CHECK(sym != NULL, "symbol %s is missing", name);
    memcpy(field, &sym, size);
}

/* api.Field = fmi2Field (fmi3Field) from lib. */
#define LOAD_FMI2(lib, api, field)                                                         \
    load_symbol((lib), "fmi2" #field, &(api).field, sizeof(api).field)
#define LOAD_FMI3(lib, api, field)                                                         \
    load_symbol((lib), "fmi3" #field, &(api).field, sizeof(api).field)

#ifdef fmi2Version
#include <stdarg.h>
/* The FMI 2.0 logger is variadic: the message is a format. With RAILRIDE_HOST_VERBOSE
 * set, every line goes to stderr. */
static inline void logger2(fmi2ComponentEnvironment env, fmi2String name, fmi2Status status,
                           fmi2String category, fmi2String message, ...) {
    char text[4096];
    va_list args;
    (void)env;
    va_start(args, message);
    vsnprintf(text, sizeof text, message, args);
    va_end(args);
    if (status >= fmi2Error) {
        errors_logged++;
    }
    if (getenv("RAILRIDE_HOST_VERBOSE")) {
        fprintf(stderr, "[%s] %s (%d): %s\n", name ? name : "?", category, (int)status, text);
    }
}

static const fmi2CallbackFunctions callbacks = {logger2, NULL, NULL, NULL, NULL};
#endif

#ifdef fmi3Version
/* FMI 3.0's logger is not variadic: the message is a plain string. */
static inline void logger3(fmi3InstanceEnvironment env, fmi3Status status, fmi3String category,
                           fmi3String message) {
    (void)env;
    if (status >= fmi3Error) {
        errors_logged++;
    }
    if (getenv("RAILRIDE_HOST_VERBOSE")) {
        fprintf(stderr, "%s (%d): %s\n", category, (int)status, message);
    }
}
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

/* `what`, then the bits of each of the n values, on one line. */
static inline void print_bits(const char *what, const double *values, size_t n) {
    size_t i;
    printf("%s", what);
    for (i = 0; i < n; i++) {
        printf(" ");
        print_hex64(bits_of(values[i]));
    }
    printf("\n");
}

/* " %.17g" for each of the n values (enough digits to read the same double back). */
static inline void print_doubles(const double *values, size_t n) {
    size_t i;
    for (i = 0; i < n; i++) {
        printf(" %.17g", values[i]);
    }
}

#endif
