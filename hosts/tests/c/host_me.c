/* A plain C11 FMI 2.0 Model Exchange host for railride (tests/host_c_me.rs runs it under
 * valgrind). It includes the official FMI 2.0 headers and the generated railride.h,
 * loads the library (common.h) and integrates the coach on its internal harmonic rail
 * with its own fixed-step RK4 loop: fmi2SetTime, fmi2SetContinuousStates,
 * fmi2GetDerivatives four times a step, fmi2CompletedIntegratorStep after it, and the
 * event iteration at the time events (the 5 s comfort block ends) or when the FMU asks.
 * At 6 s it saves and serializes the state, runs on to 12 s, restores the bytes into a
 * second instance and runs that to 12 s too: both must end bit for bit alike. Error
 * paths (a wrong nx, time going back, NaN states, NULL arrays) are refused and the
 * instance recovers with fmi2SetFMUstate. The last line before the summary is
 * `result` followed by the states, the outputs and the comfort statistics at 12 s,
 * which the Rust test compares with the library.
 *
 * usage: host_me LIBRARY GUID VR_SOURCE VR_SPEED VR_WAVELENGTH VR_FIRST_OUTPUT N_OUTPUTS
 *                VR_FIRST_COMFORT N_COMFORT
 */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fmi2Functions.h"
#include "railride.h"

#include "common.h"

typedef struct {
    fmi2InstantiateTYPE *Instantiate;
    fmi2FreeInstanceTYPE *FreeInstance;
    fmi2SetupExperimentTYPE *SetupExperiment;
    fmi2EnterInitializationModeTYPE *EnterInitializationMode;
    fmi2ExitInitializationModeTYPE *ExitInitializationMode;
    fmi2TerminateTYPE *Terminate;
    fmi2GetRealTYPE *GetReal;
    fmi2SetRealTYPE *SetReal;
    fmi2SetIntegerTYPE *SetInteger;
    fmi2GetFMUstateTYPE *GetFMUstate;
    fmi2SetFMUstateTYPE *SetFMUstate;
    fmi2FreeFMUstateTYPE *FreeFMUstate;
    fmi2SerializedFMUstateSizeTYPE *SerializedFMUstateSize;
    fmi2SerializeFMUstateTYPE *SerializeFMUstate;
    fmi2DeSerializeFMUstateTYPE *DeSerializeFMUstate;
    fmi2EnterEventModeTYPE *EnterEventMode;
    fmi2NewDiscreteStatesTYPE *NewDiscreteStates;
    fmi2EnterContinuousTimeModeTYPE *EnterContinuousTimeMode;
    fmi2CompletedIntegratorStepTYPE *CompletedIntegratorStep;
    fmi2SetTimeTYPE *SetTime;
    fmi2SetContinuousStatesTYPE *SetContinuousStates;
    fmi2GetDerivativesTYPE *GetDerivatives;
    fmi2GetEventIndicatorsTYPE *GetEventIndicators;
    fmi2GetContinuousStatesTYPE *GetContinuousStates;
    fmi2GetNominalsOfContinuousStatesTYPE *GetNominalsOfContinuousStates;
} Api;

/* The number of continuous states (numberOfContinuousStates). */
#define NX 42
/* 2^-10 s: every step and every 5 s block end is exact in binary. */
#define H (1.0 / 1024.0)
#define N_MAX 64

typedef struct {
    fmi2Component c;
    double t;
    double x[NX];
    double next_event;
} Run;

static int rhs(const Api *api, fmi2Component c, double t, const double *x, double *dx) {
    return api->SetTime(c, t) == fmi2OK && api->SetContinuousStates(c, x, NX) == fmi2OK &&
           api->GetDerivatives(c, dx, NX) == fmi2OK;
}

/* The event iteration; reads the states again when the FMU changed them. */
static void event(const Api *api, Run *r) {
    fmi2EventInfo info;
    CHECK(api->EnterEventMode(r->c) == fmi2OK, "enter event mode at %g", r->t);
    info.newDiscreteStatesNeeded = fmi2True;
    while (info.newDiscreteStatesNeeded) {
        CHECK(api->NewDiscreteStates(r->c, &info) == fmi2OK, "new discrete states");
        if (failures) {
            return;
        }
    }
    CHECK(info.nextEventTimeDefined, "no next event time");
    CHECK(!info.terminateSimulation, "the FMU asks to terminate");
    r->next_event = info.nextEventTime;
    if (info.valuesOfContinuousStatesChanged) {
        CHECK(api->GetContinuousStates(r->c, r->x, NX) == fmi2OK, "states after the event");
    }
    CHECK(api->EnterContinuousTimeMode(r->c) == fmi2OK, "continuous-time mode");
}

/* Classical RK4 with step H until `until`, an event at each time event. */
static void integrate(const Api *api, Run *r, double until) {
    double k1[NX], k2[NX], k3[NX], k4[NX], y[NX];
    int i, ok;
    while (r->t < until && !failures) {
        fmi2Boolean enter = fmi2False, terminate = fmi2False;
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
        CHECK(api->SetTime(r->c, r->t) == fmi2OK, "time");
        CHECK(api->SetContinuousStates(r->c, r->x, NX) == fmi2OK, "states");
        CHECK(api->CompletedIntegratorStep(r->c, fmi2True, &enter, &terminate) == fmi2OK,
              "completed step");
        CHECK(!terminate, "the FMU asks to terminate");
        if (enter || r->t >= r->next_event) {
            event(api, r);
        }
    }
}

static fmi2Component start(const Api *api, const char *name, const char *guid,
                           const fmi2ValueReference *vr, Run *r) {
    fmi2Integer harmonic = 3;
    fmi2Real speed = 200.0 / 3.6, wavelength = 200.0 / 3.6 / 4.0; /* 4 Hz */
    fmi2Component c = api->Instantiate(name, fmi2ModelExchange, guid, "file:///tmp",
                                       &callbacks, fmi2False, fmi2False);
    CHECK(c != NULL, "fmi2Instantiate(%s, fmi2ModelExchange) returned NULL", name);
    if (!c) {
        return NULL;
    }
    CHECK(api->SetupExperiment(c, fmi2True, 1e-6, 0.0, fmi2False, 0.0) == fmi2OK, "setup");
    CHECK(api->SetInteger(c, &vr[0], 1, &harmonic) == fmi2OK, "track.source");
    CHECK(api->SetReal(c, &vr[1], 1, &speed) == fmi2OK, "speed");
    CHECK(api->SetReal(c, &vr[2], 1, &wavelength) == fmi2OK, "wavelength");
    CHECK(api->EnterInitializationMode(c) == fmi2OK, "enter init");
    CHECK(api->ExitInitializationMode(c) == fmi2OK, "exit init");
    r->c = c;
    r->t = 0.0;
    r->next_event = 0.0;
    CHECK(api->GetContinuousStates(c, r->x, NX) == fmi2OK, "initial states");
    event(api, r);
    CHECK(r->next_event == 5.0, "first time event at %g, expected 5", r->next_event);
    return c;
}

int main(int argc, char **argv) {
    Api api;
    library_t lib;
    const char *guid;
    fmi2ValueReference vr[3], out_vr[N_MAX], comfort_vr[N_MAX];
    size_t n_out, n_comfort, i, size = 0;
    Run a, b;
    fmi2FMUstate saved = NULL, copy = NULL;
    fmi2Byte *bytes;
    double nominal[NX], ya[N_MAX], yb[N_MAX], ca[N_MAX], cb[N_MAX];

    SAME_TYPE(fmi2EnterEventMode);
    SAME_TYPE(fmi2NewDiscreteStates);
    SAME_TYPE(fmi2EnterContinuousTimeMode);
    SAME_TYPE(fmi2CompletedIntegratorStep);
    SAME_TYPE(fmi2SetTime);
    SAME_TYPE(fmi2SetContinuousStates);
    SAME_TYPE(fmi2GetDerivatives);
    SAME_TYPE(fmi2GetEventIndicators);
    SAME_TYPE(fmi2GetContinuousStates);
    SAME_TYPE(fmi2GetNominalsOfContinuousStates);

    if (argc != 10) {
        fprintf(stderr, "usage: host_me LIBRARY GUID VR_SOURCE VR_SPEED VR_WAVELENGTH "
                        "VR_FIRST_OUTPUT N_OUTPUTS VR_FIRST_COMFORT N_COMFORT\n");
        return 2;
    }
    guid = argv[2];
    for (i = 0; i < 3; i++) {
        vr[i] = (fmi2ValueReference)atoi(argv[3 + i]);
    }
    n_out = (size_t)atoi(argv[7]);
    n_comfort = (size_t)atoi(argv[9]);
    if (n_out > N_MAX || n_comfort > N_MAX) {
        return 2;
    }
    for (i = 0; i < n_out; i++) {
        out_vr[i] = (fmi2ValueReference)atoi(argv[6]) + (fmi2ValueReference)i;
    }
    for (i = 0; i < n_comfort; i++) {
        comfort_vr[i] = (fmi2ValueReference)atoi(argv[8]) + (fmi2ValueReference)i;
    }
    lib = library_open(argv[1]);
    if (!lib) {
        return 2;
    }
    LOAD_FMI2(lib, api, Instantiate);
    LOAD_FMI2(lib, api, FreeInstance);
    LOAD_FMI2(lib, api, SetupExperiment);
    LOAD_FMI2(lib, api, EnterInitializationMode);
    LOAD_FMI2(lib, api, ExitInitializationMode);
    LOAD_FMI2(lib, api, Terminate);
    LOAD_FMI2(lib, api, GetReal);
    LOAD_FMI2(lib, api, SetReal);
    LOAD_FMI2(lib, api, SetInteger);
    LOAD_FMI2(lib, api, GetFMUstate);
    LOAD_FMI2(lib, api, SetFMUstate);
    LOAD_FMI2(lib, api, FreeFMUstate);
    LOAD_FMI2(lib, api, SerializedFMUstateSize);
    LOAD_FMI2(lib, api, SerializeFMUstate);
    LOAD_FMI2(lib, api, DeSerializeFMUstate);
    LOAD_FMI2(lib, api, EnterEventMode);
    LOAD_FMI2(lib, api, NewDiscreteStates);
    LOAD_FMI2(lib, api, EnterContinuousTimeMode);
    LOAD_FMI2(lib, api, CompletedIntegratorStep);
    LOAD_FMI2(lib, api, SetTime);
    LOAD_FMI2(lib, api, SetContinuousStates);
    LOAD_FMI2(lib, api, GetDerivatives);
    LOAD_FMI2(lib, api, GetEventIndicators);
    LOAD_FMI2(lib, api, GetContinuousStates);
    LOAD_FMI2(lib, api, GetNominalsOfContinuousStates);
    if (failures) {
        return 1;
    }

    if (!start(&api, "a", guid, vr, &a) || !start(&api, "b", guid, vr, &b)) {
        return 1;
    }
    CHECK(api.GetNominalsOfContinuousStates(a.c, nominal, NX) == fmi2OK, "nominals");
    for (i = 0; i < NX; i++) {
        CHECK(nominal[i] > 0.0 && isfinite(nominal[i]), "nominal %zu = %g", i, nominal[i]);
    }
    CHECK(api.GetEventIndicators(a.c, NULL, 0) == fmi2OK, "no event indicators");

    /* a: to 6 s (one block end on the way), save and serialize, on to 12 s */
    integrate(&api, &a, 6.0);
    CHECK(a.next_event == 10.0, "next time event at %g, expected 10", a.next_event);
    CHECK(api.GetFMUstate(a.c, &saved) == fmi2OK && saved != NULL, "get state");
    CHECK(api.SerializedFMUstateSize(a.c, saved, &size) == fmi2OK && size > 0, "size");
    bytes = malloc(size);
    CHECK(api.SerializeFMUstate(a.c, saved, bytes, size) == fmi2OK, "serialize");
    b.t = a.t;
    b.next_event = a.next_event;
    memcpy(b.x, a.x, sizeof a.x);

    /* error paths on a, each refused, then recovery from the saved state */
    {
        int before = errors_logged;
        double t = a.t, x[NX], dx[NX], z = 0.0;
        memcpy(x, a.x, sizeof x);
        CHECK(api.SetContinuousStates(a.c, x, NX - 1) == fmi2Error, "a wrong nx");
        CHECK(api.SetFMUstate(a.c, saved) == fmi2OK, "recover");
        CHECK(api.GetDerivatives(a.c, dx, NX + 1) == fmi2Error, "a wrong nx");
        CHECK(api.SetFMUstate(a.c, saved) == fmi2OK, "recover");
        CHECK(api.SetTime(a.c, t - 0.5) == fmi2Error, "time before the last step");
        CHECK(api.SetFMUstate(a.c, saved) == fmi2OK, "recover");
        x[3] = NAN;
        CHECK(api.SetContinuousStates(a.c, x, NX) == fmi2Error, "a NaN state");
        CHECK(api.SetFMUstate(a.c, saved) == fmi2OK, "recover");
        CHECK(api.GetDerivatives(a.c, NULL, NX) == fmi2Error, "NULL derivatives");
        CHECK(api.SetFMUstate(a.c, saved) == fmi2OK, "recover");
        CHECK(api.GetEventIndicators(a.c, &z, 1) == fmi2Error, "an event indicator");
        CHECK(api.SetFMUstate(a.c, saved) == fmi2OK, "recover");
        CHECK(errors_logged == before + 6, "refusals without log lines (%d)",
              errors_logged - before);
    }
    integrate(&api, &a, 12.0);

    /* b: the serialized bytes of a, restored, from 6 s to 12 s */
    CHECK(api.DeSerializeFMUstate(b.c, bytes, size, &copy) == fmi2OK, "deserialize");
    CHECK(api.SetFMUstate(b.c, copy) == fmi2OK, "restore a's state into b");
    integrate(&api, &b, 12.0);

    CHECK(memcmp(a.x, b.x, sizeof a.x) == 0, "b restored from a's bytes differs from a");
    CHECK(api.GetReal(a.c, out_vr, n_out, ya) == fmi2OK, "outputs of a");
    CHECK(api.GetReal(b.c, out_vr, n_out, yb) == fmi2OK, "outputs of b");
    CHECK(memcmp(ya, yb, n_out * sizeof ya[0]) == 0, "outputs of a and b differ");
    CHECK(api.GetReal(a.c, comfort_vr, n_comfort, ca) == fmi2OK, "comfort of a");
    CHECK(api.GetReal(b.c, comfort_vr, n_comfort, cb) == fmi2OK, "comfort of b");
    CHECK(memcmp(ca, cb, n_comfort * sizeof ca[0]) == 0, "comfort of a and b differ");
    CHECK(fabs(ya[3]) > 1e-4, "the rail moves the coach (aw_C = %g)", ya[3]);

    printf("result");
    print_doubles(a.x, NX);
    print_doubles(ya, n_out);
    print_doubles(ca, n_comfort);
    printf("\n");

    CHECK(api.FreeFMUstate(a.c, &saved) == fmi2OK && saved == NULL, "free state");
    CHECK(api.FreeFMUstate(b.c, &copy) == fmi2OK && copy == NULL, "free copy");
    CHECK(api.EnterEventMode(a.c) == fmi2OK && api.Terminate(a.c) == fmi2OK, "terminate a");
    CHECK(api.Terminate(b.c) == fmi2OK, "terminate b in continuous-time mode");
    api.FreeInstance(a.c);
    api.FreeInstance(b.c);
    free(bytes);
    library_close(lib);
    return summary("host_me");
}
