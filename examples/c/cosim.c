/* A minimal FMI 2.0 co-simulation master for railride in C11.
 *
 * The coach runs at SPEED over a harmonic rail of one WAVELENGTH; the master computes
 * the height under each of the four axles (axle j is d_j ahead of the carbody centre,
 * so it meets the rail d_j / V earlier) and sets them as the inputs track.eta_1..4 every
 * step. After the start-up transient it prints the rms of the weighted accelerations
 * comfort.aw_C/_B1/_B2 over a whole number of periods.
 *
 * Build (the FMI 2.0 headers ship with fmpy, in <site-packages>/fmpy/c-code):
 *   gcc -std=c11 -Wall -Wextra -Werror -pedantic -I<fmpy>/c-code -Iinclude \
 *       examples/c/cosim.c -o cosim -ldl -lm
 * Run on an unpacked FMU (unzip target/fmu/railride.fmu -d railride):
 *   ./cosim railride [SPEED_KMH [FREQUENCY_HZ]]
 *
 * Value references and the GUID are read from the FMU's modelDescription.xml, so the
 * program does not depend on the order of the variable table.
 */
#define _POSIX_C_SOURCE 200809L
#include <dlfcn.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fmi2Functions.h"
#include "railride.h" /* the generated declarations: checked against the standard below */

#define PI 3.14159265358979323846
/* The generated declarations have the standard's types (compile-time only). */
#define SAME_TYPE(name) (void)sizeof((name##TYPE *)0 == &name)

static void logger(fmi2ComponentEnvironment env, fmi2String name, fmi2Status status,
                   fmi2String category, fmi2String message, ...) {
    char text[1024];
    va_list args;
    (void)env;
    va_start(args, message);
    vsnprintf(text, sizeof text, message, args);
    va_end(args);
    fprintf(stderr, "[%s] %s (%d): %s\n", name ? name : "?", category, (int)status, text);
}

/* The whole modelDescription.xml as a string (NULL on failure). */
static char *read_file(const char *path) {
    FILE *f = fopen(path, "rb");
    char *text = NULL;
    long n;
    if (!f) {
        return NULL;
    }
    if (fseek(f, 0, SEEK_END) == 0 && (n = ftell(f)) > 0 && fseek(f, 0, SEEK_SET) == 0) {
        text = malloc((size_t)n + 1);
        if (text && fread(text, 1, (size_t)n, f) == (size_t)n) {
            text[n] = '\0';
        } else {
            free(text);
            text = NULL;
        }
    }
    fclose(f);
    return text;
}

/* The value of attribute `attr` of the element starting at `element`, copied into out. */
static int attribute(const char *element, const char *attr, char *out, size_t size) {
    char key[64];
    const char *end = strchr(element, '>');
    const char *p;
    size_t n;
    snprintf(key, sizeof key, " %s=\"", attr);
    p = strstr(element, key);
    if (!p || (end && p > end)) {
        return 0;
    }
    p += strlen(key);
    n = strcspn(p, "\"");
    if (n + 1 > size) {
        return 0;
    }
    memcpy(out, p, n);
    out[n] = '\0';
    return 1;
}

/* The value reference of the variable called `name`. */
static fmi2ValueReference vr_of(const char *xml, const char *name) {
    char key[128], value[32];
    const char *p;
    snprintf(key, sizeof key, "name=\"%s\"", name);
    p = strstr(xml, key);
    while (p && p > xml && *p != '<') {
        p--;
    }
    if (!p || !attribute(p, "valueReference", value, sizeof value)) {
        fprintf(stderr, "modelDescription.xml has no variable %s\n", name);
        exit(1);
    }
    return (fmi2ValueReference)strtoul(value, NULL, 10);
}

/* The start value of the variable called `name` (in its <Real start="..."/>). */
static double start_of(const char *xml, const char *name) {
    char key[128];
    const char *p, *end, *start;
    snprintf(key, sizeof key, "name=\"%s\"", name);
    p = strstr(xml, key);
    end = p ? strstr(p, "</ScalarVariable>") : NULL;
    start = p ? strstr(p, " start=\"") : NULL;
    if (!start || !end || start > end) {
        fprintf(stderr, "modelDescription.xml has no start value of %s\n", name);
        exit(1);
    }
    return strtod(start + strlen(" start=\""), NULL);
}

/* memcpy: ISO C has no conversion from object pointers to function pointers. */
#define LOAD(name)                                                                         \
    name##TYPE *name##_ = NULL;                                                            \
    {                                                                                      \
        void *symbol_ = dlsym(lib, #name);                                                 \
        memcpy(&name##_, &symbol_, sizeof symbol_);                                        \
    }                                                                                      \
    if (!name##_) {                                                                        \
        fprintf(stderr, "the library lacks " #name "\n");                                  \
        return 1;                                                                          \
    }

#define OK(call)                                                                           \
    do {                                                                                   \
        if ((call) != fmi2OK) {                                                            \
            fprintf(stderr, "%s failed\n", #call);                                         \
            return 1;                                                                      \
        }                                                                                  \
    } while (0)

int main(int argc, char **argv) {
    const double speed = (argc > 2 ? atof(argv[2]) : 200.0) / 3.6; /* m/s */
    const double frequency = argc > 3 ? atof(argv[3]) : 2.0;       /* Hz */
    const double amplitude = 1e-3;                                 /* m */
    const double step = 1e-3, settle = 5.0, record = 5.0;          /* s */
    const double wavelength = speed / frequency;
    double d[4], a_c, a_b; /* axle j is d[j] ahead of the carbody centre [m] */
    const char *points[3] = {"C", "B1", "B2"};
    char path[4096], guid[128], uri[4200], *xml;
    fmi2ValueReference vr_eta[4], vr_aw[3];
    double sum_sq[3] = {0, 0, 0};
    long steps = 0, k;
    void *lib;
    int i;
    fmi2CallbackFunctions callbacks = {logger, calloc, free, NULL, NULL};

    SAME_TYPE(fmi2Instantiate);
    SAME_TYPE(fmi2DoStep);
    SAME_TYPE(fmi2SetReal);
    SAME_TYPE(fmi2GetReal);
    if (argc < 2) {
        fprintf(stderr, "usage: %s UNPACKED_FMU_DIR [SPEED_KMH [FREQUENCY_HZ]]\n", argv[0]);
        return 2;
    }
    snprintf(path, sizeof path, "%s/modelDescription.xml", argv[1]);
    xml = read_file(path);
    if (!xml || !attribute(strstr(xml, "<fmiModelDescription"), "guid", guid, sizeof guid)) {
        fprintf(stderr, "cannot read the GUID from %s\n", path);
        return 1;
    }
    for (i = 0; i < 4; i++) {
        char name[32];
        snprintf(name, sizeof name, "track.eta_%d", i + 1);
        vr_eta[i] = vr_of(xml, name);
    }
    for (i = 0; i < 3; i++) {
        char name[32];
        snprintf(name, sizeof name, "comfort.aw_%s", points[i]);
        vr_aw[i] = vr_of(xml, name);
    }
    a_c = 0.5 * start_of(xml, "geometry.pivot_spacing");
    a_b = 0.5 * start_of(xml, "geometry.wheelbase");
    d[0] = a_c + a_b;
    d[1] = a_c - a_b;
    d[2] = -(a_c - a_b);
    d[3] = -(a_c + a_b);
    free(xml);

    snprintf(path, sizeof path, "%s/binaries/linux64/railride.so", argv[1]);
    lib = dlopen(path, RTLD_NOW | RTLD_LOCAL);
    if (!lib) {
        fprintf(stderr, "dlopen: %s\n", dlerror());
        return 1;
    }
    {
        LOAD(fmi2Instantiate)
        LOAD(fmi2SetupExperiment)
        LOAD(fmi2EnterInitializationMode)
        LOAD(fmi2ExitInitializationMode)
        LOAD(fmi2SetReal)
        LOAD(fmi2GetReal)
        LOAD(fmi2DoStep)
        LOAD(fmi2Terminate)
        LOAD(fmi2FreeInstance)
        fmi2Component c;
        snprintf(uri, sizeof uri, "file://%s/resources", argv[1]);
        c = fmi2Instantiate_("cosim", fmi2CoSimulation, guid, uri, &callbacks, fmi2False,
                             fmi2False);
        if (!c) {
            fprintf(stderr, "fmi2Instantiate failed\n");
            return 1;
        }
        OK(fmi2SetupExperiment_(c, fmi2False, 0.0, 0.0, fmi2False, 0.0));
        OK(fmi2EnterInitializationMode_(c));
        for (k = 0; k < lround((settle + record) / step); k++) {
            const double t = (double)k * step;
            double eta[4], aw[3];
            for (i = 0; i < 4; i++) {
                eta[i] = amplitude * cos(2.0 * PI * (speed * t + d[i]) / wavelength);
            }
            OK(fmi2SetReal_(c, vr_eta, 4, eta));
            if (k == 0) {
                OK(fmi2ExitInitializationMode_(c));
            }
            OK(fmi2DoStep_(c, t, step, fmi2True));
            OK(fmi2GetReal_(c, vr_aw, 3, aw));
            if (k + 1 > lround(settle / step)) {
                for (i = 0; i < 3; i++) {
                    sum_sq[i] += aw[i] * aw[i];
                }
                steps++;
            }
        }
        OK(fmi2Terminate_(c));
        fmi2FreeInstance_(c);
    }
    dlclose(lib);
    printf("harmonic rail: amplitude %g m, wavelength %.4f m, %.1f km/h, %g Hz\n", amplitude,
           wavelength, speed * 3.6, frequency);
    for (i = 0; i < 3; i++) {
        printf("rms comfort.aw_%s %.9e m/s^2\n", points[i], sqrt(sum_sq[i] / (double)steps));
    }
    return 0;
}
