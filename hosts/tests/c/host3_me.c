/* A plain C11 FMI 3.0 Model Exchange host for railride-fmi3.fmu (hosts/tests/host_c_me.rs
 * runs it under valgrind), the FMI 3.0 counterpart of host_me.c. It includes the official
 * FMI 3.0 headers and the generated railride_fmi3.h (SAME_TYPE checks each function it
 * calls against the standard's type), loads the library (common.h) and integrates the
 * coach on its internal harmonic rail with its own fixed-step RK4 loop: fmi3SetTime,
 * fmi3SetContinuousStates, fmi3GetContinuousStateDerivatives four times a step,
 * fmi3CompletedIntegratorStep after it, and the event iteration (fmi3EnterEventMode,
 * fmi3UpdateDiscreteStates until no update is needed, fmi3EnterContinuousTimeMode) at
 * the time events (the 5 s comfort block ends) or when the FMU asks. At 6 s it saves and
 * serializes the state, runs on to 12 s, restores the bytes into a second instance and
 * runs that to 12 s too: both must end bit for bit alike. Error paths (wrong lengths,
 * time going back or NaN, NaN states, NULL arrays and flags, an event indicator, calls
 * of the wrong mode or interface, a parameter in continuous-time mode) are refused with a
 * log line, change neither the states nor the outputs, and the instance recovers with
 * fmi3SetFMUState. The last line before the summary is `result` followed by the states,
 * the outputs and the comfort statistics at 12 s, which the Rust test compares with the
 * library and with host_me.c's.
 *
 * usage: host3_me LIBRARY TOKEN VR_SOURCE VR_SPEED VR_WAVELENGTH VR_FIRST_OUTPUT N_OUTPUTS
 *                 VR_FIRST_COMFORT N_COMFORT
 */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fmi3Functions.h"
#include "railride_fmi3.h"

#include "common.h"

typedef struct {
    fmi3InstantiateModelExchangeTYPE *InstantiateModelExchange;
    fmi3FreeInstanceTYPE *FreeInstance;
    fmi3EnterInitializationModeTYPE *EnterInitializationMode;
    fmi3ExitInitializationModeTYPE *ExitInitializationMode;
    fmi3TerminateTYPE *Terminate;
    fmi3ResetTYPE *Reset;
    fmi3GetFloat64TYPE *GetFloat64;
    fmi3SetFloat64TYPE *SetFloat64;
    fmi3SetInt64TYPE *SetInt64;
    fmi3GetFMUStateTYPE *GetFMUState;
    fmi3SetFMUStateTYPE *SetFMUState;
    fmi3FreeFMUStateTYPE *FreeFMUState;
    fmi3SerializedFMUStateSizeTYPE *SerializedFMUStateSize;
    fmi3SerializeFMUStateTYPE *SerializeFMUState;
    fmi3DeserializeFMUStateTYPE *DeserializeFMUState;
    fmi3EnterEventModeTYPE *EnterEventMode;
    fmi3UpdateDiscreteStatesTYPE *UpdateDiscreteStates;
    fmi3EnterContinuousTimeModeTYPE *EnterContinuousTimeMode;
    fmi3CompletedIntegratorStepTYPE *CompletedIntegratorStep;
    fmi3SetTimeTYPE *SetTime;
    fmi3SetContinuousStatesTYPE *SetContinuousStates;
    fmi3GetContinuousStateDerivativesTYPE *GetContinuousStateDerivatives;
    fmi3GetEventIndicatorsTYPE *GetEventIndicators;
    fmi3GetContinuousStatesTYPE *GetContinuousStates;
    fmi3GetNominalsOfContinuousStatesTYPE *GetNominalsOfContinuousStates;
    fmi3GetNumberOfEventIndicatorsTYPE *GetNumberOfEventIndicators;
    fmi3GetNumberOfContinuousStatesTYPE *GetNumberOfContinuousStates;
    fmi3DoStepTYPE *DoStep;
} Api;

/* The number of continuous states (fmi3GetNumberOfContinuousStates says so too). */
#define NX 42
/* 2^-10 s: every step and every 5 s block end is exact in binary. */
#define H (1.0 / 1024.0)
#define N_MAX 64

typedef struct {
    fmi3Instance c;
    double t;
    double x[NX];
    double next_event;
} Run;

static int rhs(const Api *api, fmi3Instance c, double t, const double *x, double *dx) {
    return api->SetTime(c, t) == fmi3OK && api->SetContinuousStates(c, x, NX) == fmi3OK &&
           api->GetContinuousStateDerivatives(c, dx, NX) == fmi3OK;
}

/* The event iteration, from Event Mode (`enter`: from Continuous-Time Mode) back to
 * Continuous-Time Mode; reads the states again when an update changed them. */
static void event(const Api *api, Run *r, int enter) {
    fmi3Boolean again = fmi3True, terminate = fmi3True, nominals = fmi3True;
    fmi3Boolean values = fmi3False, defined = fmi3False, changed = fmi3False;
    fmi3Float64 next = -1.0;
    if (enter) {
        CHECK(api->EnterEventMode(r->c) == fmi3OK, "enter event mode at %g", r->t);
    }
    while (again) {
        CHECK(api->UpdateDiscreteStates(r->c, &again, &terminate, &nominals, &values, &defined,
                                        &next) == fmi3OK,
              "update discrete states at %g", r->t);
        if (failures) {
            return;
        }
        CHECK(!terminate, "the FMU asks to terminate");
        CHECK(!nominals, "the nominals changed");
        changed = changed || values;
    }
    CHECK(defined, "no next event time");
    r->next_event = next;
    if (changed) {
        CHECK(api->GetContinuousStates(r->c, r->x, NX) == fmi3OK, "states after the event");
    }
    CHECK(api->EnterContinuousTimeMode(r->c) == fmi3OK, "continuous-time mode");
}

/* Classical RK4 with step H until `until`, an event at each time event. */
static void integrate(const Api *api, Run *r, double until) {
    double k1[NX], k2[NX], k3[NX], k4[NX], y[NX];
    int i, ok;
    while (r->t < until && !failures) {
        fmi3Boolean enter = fmi3True, terminate = fmi3True;
        double t = r->t;
        ok = rhs(api, r->c, t, r->x, k1);
        for (i = 0; i < NX; i++) {
            y[i] = r->x[i] + 0.5 * H * k1[i];
        }
        ok = ok && rhs(api, r->c, t + 0.5 * H, y, k2);
        for (i = 0; i < NX; i++) {
            y[i] = r->x[i] + 0.5 * H * k2[i];
        }
        ok = ok && rhs(api, r->c, t + 0.5 * H, y, k3);
        for (i = 0; i < NX; i++) {
            y[i] = r->x[i] + H * k3[i];
        }
        ok = ok && rhs(api, r->c, t + H, y, k4);
        CHECK(ok, "derivatives at t = %g", t);
        for (i = 0; i < NX; i++) {
            r->x[i] = r->x[i] + H / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
        }
        r->t = t + H;
        CHECK(api->SetTime(r->c, r->t) == fmi3OK, "time");
        CHECK(api->SetContinuousStates(r->c, r->x, NX) == fmi3OK, "states");
        CHECK(api->CompletedIntegratorStep(r->c, fmi3True, &enter, &terminate) == fmi3OK,
              "completed step");
        CHECK(!terminate, "the FMU asks to terminate");
        if (enter || r->t >= r->next_event) {
            event(api, r, 1);
        }
    }
}

static fmi3Instance start(const Api *api, const char *name, const char *token,
                          const fmi3ValueReference *vr, Run *r) {
    fmi3Int64 harmonic = 3;
    fmi3Float64 speed = 200.0 / 3.6, wavelength = 200.0 / 3.6 / 4.0; /* 4 Hz */
    fmi3Instance c = api->InstantiateModelExchange(name, token, NULL, fmi3False, fmi3False, NULL,
                                                   logger3);
    CHECK(c != NULL, "fmi3InstantiateModelExchange(%s) returned NULL", name);
    if (!c) {
        return NULL;
    }
    CHECK(api->SetInt64(c, &vr[0], 1, &harmonic, 1) == fmi3OK, "track.source");
    CHECK(api->SetFloat64(c, &vr[1], 1, &speed, 1) == fmi3OK, "speed");
    CHECK(api->SetFloat64(c, &vr[2], 1, &wavelength, 1) == fmi3OK, "wavelength");
    CHECK(api->EnterInitializationMode(c, fmi3True, 1e-6, 0.0, fmi3False, 0.0) == fmi3OK,
          "enter init");
    CHECK(api->ExitInitializationMode(c) == fmi3OK, "exit init");
    r->c = c;
    r->t = 0.0;
    r->next_event = 0.0;
    CHECK(api->GetContinuousStates(c, r->x, NX) == fmi3OK, "initial states");
    /* fmi3ExitInitializationMode leads to Event Mode */
    event(api, r, 0);
    CHECK(r->next_event == 5.0, "first time event at %g, expected 5", r->next_event);
    return c;
}

/* The states and the outputs of `c`, read where reading is allowed (also in Error). */
static void snapshot(const Api *api, fmi3Instance c, const fmi3ValueReference *out_vr,
                     size_t n_out, double *x, double *y) {
    CHECK(api->GetContinuousStates(c, x, NX) == fmi3OK, "read the states");
    CHECK(api->GetFloat64(c, out_vr, n_out, y, n_out) == fmi3OK, "read the outputs");
}

int main(int argc, char **argv) {
    Api api;
    library_t lib;
    const char *token;
    fmi3ValueReference vr[3], out_vr[N_MAX], comfort_vr[N_MAX];
    size_t n_out, n_comfort, i, size = 0, n = 0;
    Run a, b;
    fmi3FMUState saved = NULL, copy = NULL;
    fmi3Byte *bytes;
    double nominal[NX], ya[N_MAX], yb[N_MAX], ca[N_MAX], cb[N_MAX];

    SAME_TYPE(fmi3InstantiateModelExchange);
    SAME_TYPE(fmi3FreeInstance);
    SAME_TYPE(fmi3EnterInitializationMode);
    SAME_TYPE(fmi3ExitInitializationMode);
    SAME_TYPE(fmi3Terminate);
    SAME_TYPE(fmi3Reset);
    SAME_TYPE(fmi3GetFloat64);
    SAME_TYPE(fmi3SetFloat64);
    SAME_TYPE(fmi3SetInt64);
    SAME_TYPE(fmi3GetFMUState);
    SAME_TYPE(fmi3SetFMUState);
    SAME_TYPE(fmi3FreeFMUState);
    SAME_TYPE(fmi3SerializedFMUStateSize);
    SAME_TYPE(fmi3SerializeFMUState);
    SAME_TYPE(fmi3DeserializeFMUState);
    SAME_TYPE(fmi3EnterEventMode);
    SAME_TYPE(fmi3UpdateDiscreteStates);
    SAME_TYPE(fmi3EnterContinuousTimeMode);
    SAME_TYPE(fmi3CompletedIntegratorStep);
    SAME_TYPE(fmi3SetTime);
    SAME_TYPE(fmi3SetContinuousStates);
    SAME_TYPE(fmi3GetContinuousStateDerivatives);
    SAME_TYPE(fmi3GetEventIndicators);
    SAME_TYPE(fmi3GetContinuousStates);
    SAME_TYPE(fmi3GetNominalsOfContinuousStates);
    SAME_TYPE(fmi3GetNumberOfEventIndicators);
    SAME_TYPE(fmi3GetNumberOfContinuousStates);
    SAME_TYPE(fmi3DoStep);

    if (argc != 10) {
        fprintf(stderr, "usage: host3_me LIBRARY TOKEN VR_SOURCE VR_SPEED VR_WAVELENGTH "
                        "VR_FIRST_OUTPUT N_OUTPUTS VR_FIRST_COMFORT N_COMFORT\n");
        return 2;
    }
    token = argv[2];
    for (i = 0; i < 3; i++) {
        vr[i] = (fmi3ValueReference)atoi(argv[3 + i]);
    }
    n_out = (size_t)atoi(argv[7]);
    n_comfort = (size_t)atoi(argv[9]);
    if (n_out > N_MAX || n_comfort > N_MAX) {
        return 2;
    }
    for (i = 0; i < n_out; i++) {
        out_vr[i] = (fmi3ValueReference)atoi(argv[6]) + (fmi3ValueReference)i;
    }
    for (i = 0; i < n_comfort; i++) {
        comfort_vr[i] = (fmi3ValueReference)atoi(argv[8]) + (fmi3ValueReference)i;
    }
    lib = library_open(argv[1]);
    if (!lib) {
        return 2;
    }
    LOAD_FMI3(lib, api, InstantiateModelExchange);
    LOAD_FMI3(lib, api, FreeInstance);
    LOAD_FMI3(lib, api, EnterInitializationMode);
    LOAD_FMI3(lib, api, ExitInitializationMode);
    LOAD_FMI3(lib, api, Terminate);
    LOAD_FMI3(lib, api, Reset);
    LOAD_FMI3(lib, api, GetFloat64);
    LOAD_FMI3(lib, api, SetFloat64);
    LOAD_FMI3(lib, api, SetInt64);
    LOAD_FMI3(lib, api, GetFMUState);
    LOAD_FMI3(lib, api, SetFMUState);
    LOAD_FMI3(lib, api, FreeFMUState);
    LOAD_FMI3(lib, api, SerializedFMUStateSize);
    LOAD_FMI3(lib, api, SerializeFMUState);
    LOAD_FMI3(lib, api, DeserializeFMUState);
    LOAD_FMI3(lib, api, EnterEventMode);
    LOAD_FMI3(lib, api, UpdateDiscreteStates);
    LOAD_FMI3(lib, api, EnterContinuousTimeMode);
    LOAD_FMI3(lib, api, CompletedIntegratorStep);
    LOAD_FMI3(lib, api, SetTime);
    LOAD_FMI3(lib, api, SetContinuousStates);
    LOAD_FMI3(lib, api, GetContinuousStateDerivatives);
    LOAD_FMI3(lib, api, GetEventIndicators);
    LOAD_FMI3(lib, api, GetContinuousStates);
    LOAD_FMI3(lib, api, GetNominalsOfContinuousStates);
    LOAD_FMI3(lib, api, GetNumberOfEventIndicators);
    LOAD_FMI3(lib, api, GetNumberOfContinuousStates);
    LOAD_FMI3(lib, api, DoStep);
    if (failures) {
        return 1;
    }

    if (!start(&api, "a", token, vr, &a) || !start(&api, "b", token, vr, &b)) {
        return 1;
    }
    CHECK(api.GetNumberOfContinuousStates(a.c, &n) == fmi3OK && n == NX,
          "%lu continuous states", (unsigned long)n);
    CHECK(api.GetNumberOfEventIndicators(a.c, &n) == fmi3OK && n == 0, "%lu event indicators",
          (unsigned long)n);
    CHECK(api.GetNominalsOfContinuousStates(a.c, nominal, NX) == fmi3OK, "nominals");
    for (i = 0; i < NX; i++) {
        CHECK(nominal[i] > 0.0 && isfinite(nominal[i]), "nominal %lu = %g", (unsigned long)i,
              nominal[i]);
    }
    CHECK(api.GetEventIndicators(a.c, NULL, 0) == fmi3OK, "no event indicators");

    /* a: to 6 s (one block end on the way), save and serialize, on to 12 s */
    integrate(&api, &a, 6.0);
    CHECK(a.next_event == 10.0, "next time event at %g, expected 10", a.next_event);
    CHECK(api.GetFMUState(a.c, &saved) == fmi3OK && saved != NULL, "get state");
    CHECK(api.SerializedFMUStateSize(a.c, saved, &size) == fmi3OK && size > 0, "size");
    bytes = malloc(size);
    CHECK(api.SerializeFMUState(a.c, saved, bytes, size) == fmi3OK, "serialize");
    b.t = a.t;
    b.next_event = a.next_event;
    memcpy(b.x, a.x, sizeof a.x);

    /* error paths on a, each refused with a log line and changing nothing, then recovery
     * from the saved state */
    {
        int before = errors_logged, refused = 0;
        double t = a.t, x[NX], dx[NX], z = 0.0, x0[NX], y0[N_MAX], x1[NX], y1[N_MAX];
        fmi3Boolean flag = fmi3False, flags[5];
        fmi3Float64 next = 0.0, speed = 50.0;
        memcpy(x, a.x, sizeof x);
        snapshot(&api, a.c, out_vr, n_out, x0, y0);
#define REFUSED(call)                                                                      \
    do {                                                                                   \
        CHECK((call) == fmi3Error, "accepted: %s", #call);                                 \
        snapshot(&api, a.c, out_vr, n_out, x1, y1);                                        \
        CHECK(memcmp(x0, x1, sizeof x0) == 0, "states changed by %s", #call);              \
        CHECK(memcmp(y0, y1, n_out * sizeof y0[0]) == 0, "outputs changed by %s", #call);  \
        CHECK(api.SetFMUState(a.c, saved) == fmi3OK, "recover from %s", #call);            \
        refused++;                                                                         \
    } while (0)
        REFUSED(api.SetContinuousStates(a.c, x, NX - 1));
        REFUSED(api.GetContinuousStateDerivatives(a.c, dx, NX + 1));
        REFUSED(api.SetTime(a.c, t - 0.5));
        REFUSED(api.SetTime(a.c, NAN));
        x[3] = NAN;
        REFUSED(api.SetContinuousStates(a.c, x, NX));
        x[3] = INFINITY;
        REFUSED(api.SetContinuousStates(a.c, x, NX));
        REFUSED(api.SetContinuousStates(a.c, NULL, NX));
        REFUSED(api.GetContinuousStateDerivatives(a.c, NULL, NX));
        REFUSED(api.GetEventIndicators(a.c, &z, 1));
        REFUSED(api.CompletedIntegratorStep(a.c, fmi3True, NULL, &flag));
        REFUSED(api.GetNumberOfContinuousStates(a.c, NULL));
        REFUSED(api.SetFloat64(a.c, &vr[1], 1, &speed, 1));
        /* Event Mode functions in Continuous-Time Mode, a Co-Simulation one */
        REFUSED(api.UpdateDiscreteStates(a.c, &flags[0], &flags[1], &flags[2], &flags[3],
                                         &flags[4], &next));
        REFUSED(api.EnterContinuousTimeMode(a.c));
        REFUSED(api.DoStep(a.c, t, H, fmi3True, &flags[0], &flags[1], &flags[2], &next));
#undef REFUSED
        CHECK(errors_logged == before + refused, "refusals without log lines (%d of %d)",
              errors_logged - before, refused);
    }
    integrate(&api, &a, 12.0);

    /* b: the serialized bytes of a, restored, from 6 s to 12 s */
    CHECK(api.DeserializeFMUState(b.c, bytes, size, &copy) == fmi3OK, "deserialize");
    CHECK(api.SetFMUState(b.c, copy) == fmi3OK, "restore a's state into b");
    integrate(&api, &b, 12.0);

    CHECK(memcmp(a.x, b.x, sizeof a.x) == 0, "b restored from a's bytes differs from a");
    CHECK(api.GetFloat64(a.c, out_vr, n_out, ya, n_out) == fmi3OK, "outputs of a");
    CHECK(api.GetFloat64(b.c, out_vr, n_out, yb, n_out) == fmi3OK, "outputs of b");
    CHECK(memcmp(ya, yb, n_out * sizeof ya[0]) == 0, "outputs of a and b differ");
    CHECK(api.GetFloat64(a.c, comfort_vr, n_comfort, ca, n_comfort) == fmi3OK, "comfort of a");
    CHECK(api.GetFloat64(b.c, comfort_vr, n_comfort, cb, n_comfort) == fmi3OK, "comfort of b");
    CHECK(memcmp(ca, cb, n_comfort * sizeof ca[0]) == 0, "comfort of a and b differ");
    CHECK(fabs(ya[3]) > 1e-4, "the rail moves the coach (aw_C = %g)", ya[3]);

    printf("result");
    print_doubles(a.x, NX);
    print_doubles(ya, n_out);
    print_doubles(ca, n_comfort);
    printf("\n");

    CHECK(api.FreeFMUState(a.c, &saved) == fmi3OK && saved == NULL, "free state");
    CHECK(api.FreeFMUState(b.c, &copy) == fmi3OK && copy == NULL, "free copy");
    CHECK(api.EnterEventMode(a.c) == fmi3OK && api.Terminate(a.c) == fmi3OK, "terminate a");
    CHECK(api.Terminate(b.c) == fmi3OK, "terminate b in continuous-time mode");
    CHECK(api.Reset(b.c) == fmi3OK, "reset b");
    api.FreeInstance(a.c);
    api.FreeInstance(b.c);
    free(bytes);
    library_close(lib);
    return summary("host3_me");
}
