/* A plain C11 FMI 3.0 Co-Simulation host for railride-fmi3.fmu (the host tests run it
 * under valgrind on x86_64-linux, and on x86_64-windows under wine and aarch64-linux
 * under qemu). It includes the official FMI 3.0 headers and the generated
 * railride_fmi3.h, so the generated declarations must agree with the standard's (the
 * compiler sees both; SAME_TYPE checks each of the 75 functions against its TYPE); it
 * loads the library (common.h), runs two instances, saves, serializes and restores
 * states, exercises error paths and the refusals of what railride does not offer, and
 * checks results: linearity between the instances, bit-identical replays after a
 * restore, that Scheduled Execution instantiates to NULL and Model Exchange does not
 * (host3_me.c runs it). It prints the outputs' and the serialized state's bits, which
 * must be the same on every platform.
 *
 * usage: host3 LIBRARY TOKEN VR_ETA_1 VR_FIRST_OUTPUT N_OUTPUTS VR_ZETA VR_SOURCE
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
    fmi3GetVersionTYPE *GetVersion;
    fmi3InstantiateCoSimulationTYPE *InstantiateCoSimulation;
    fmi3InstantiateModelExchangeTYPE *InstantiateModelExchange;
    fmi3InstantiateScheduledExecutionTYPE *InstantiateScheduledExecution;
    fmi3FreeInstanceTYPE *FreeInstance;
    fmi3EnterInitializationModeTYPE *EnterInitializationMode;
    fmi3ExitInitializationModeTYPE *ExitInitializationMode;
    fmi3TerminateTYPE *Terminate;
    fmi3ResetTYPE *Reset;
    fmi3GetFloat64TYPE *GetFloat64;
    fmi3SetFloat64TYPE *SetFloat64;
    fmi3GetInt64TYPE *GetInt64;
    fmi3SetInt64TYPE *SetInt64;
    fmi3GetFMUStateTYPE *GetFMUState;
    fmi3SetFMUStateTYPE *SetFMUState;
    fmi3FreeFMUStateTYPE *FreeFMUState;
    fmi3SerializedFMUStateSizeTYPE *SerializedFMUStateSize;
    fmi3SerializeFMUStateTYPE *SerializeFMUState;
    fmi3DeserializeFMUStateTYPE *DeserializeFMUState;
    fmi3DoStepTYPE *DoStep;
    fmi3GetDirectionalDerivativeTYPE *GetDirectionalDerivative;
    fmi3GetAdjointDerivativeTYPE *GetAdjointDerivative;
    fmi3GetClockTYPE *GetClock;
    fmi3EnterEventModeTYPE *EnterEventMode;
    fmi3GetContinuousStatesTYPE *GetContinuousStates;
} Api;

#define N_MAX 64
#define H 1e-3

static fmi3Instance instantiate(const Api *api, const char *name, const char *token) {
    return api->InstantiateCoSimulation(name, token, NULL, fmi3False, fmi3False, fmi3False,
                                        fmi3False, NULL, 0, NULL, logger3, NULL);
}

static fmi3Instance start(const Api *api, const char *name, const char *token,
                          unsigned vr_eta, double eta0) {
    fmi3ValueReference vr[4];
    fmi3Float64 eta[4];
    int j;
    fmi3Instance c = instantiate(api, name, token);
    CHECK(c != NULL, "fmi3InstantiateCoSimulation(%s) returned NULL", name);
    if (!c) {
        return NULL;
    }
    CHECK(api->EnterInitializationMode(c, fmi3False, 0.0, 0.0, fmi3False, 0.0) == fmi3OK,
          "enter init");
    for (j = 0; j < 4; j++) {
        vr[j] = vr_eta + (unsigned)j;
        eta[j] = eta0;
    }
    CHECK(api->SetFloat64(c, vr, 4, eta, 4) == fmi3OK, "set initial eta");
    CHECK(api->ExitInitializationMode(c) == fmi3OK, "exit init");
    return c;
}

static fmi3Status step(const Api *api, fmi3Instance c, double t) {
    fmi3Boolean event = fmi3True, terminate = fmi3True, early = fmi3True;
    fmi3Float64 last = -1.0;
    fmi3Status s = api->DoStep(c, t, H, fmi3True, &event, &terminate, &early, &last);
    if (s == fmi3OK) {
        CHECK(!event && !terminate && !early && last == t + H, "step flags at %g", t);
    }
    return s;
}

/* n steps from step index k0 with eta_j(t) = amp * sin(2 pi 1.7 (t - 0.1 j)); outputs
 * after every step go to out[step][output]. */
static void run(const Api *api, fmi3Instance c, unsigned vr_eta, unsigned vr_out, size_t n_out,
                double amp, int k0, int n, double (*out)[N_MAX]) {
    fmi3ValueReference vr[4], ovr[N_MAX];
    fmi3Float64 eta[4];
    int k, j;
    size_t i;
    for (i = 0; i < n_out; i++) {
        ovr[i] = vr_out + (unsigned)i;
    }
    for (k = k0; k < k0 + n; k++) {
        double t = k * H;
        for (j = 0; j < 4; j++) {
            vr[j] = vr_eta + (unsigned)j;
            eta[j] = amp * portable_sin(2.0 * 3.141592653589793 * 1.7 * (t - 0.1 * j));
        }
        CHECK(api->SetFloat64(c, vr, 4, eta, 4) == fmi3OK, "set eta at step %d", k);
        CHECK(step(api, c, t) == fmi3OK, "step %d", k);
        CHECK(api->GetFloat64(c, ovr, n_out, out[k - k0], n_out) == fmi3OK,
              "outputs at step %d", k);
    }
}

int main(int argc, char **argv) {
    Api api;
    library_t lib;
    const char *token;
    unsigned vr_eta, vr_out, vr_zeta, vr_source;
    size_t n_out, i, size = 0;
    fmi3Instance a, b;
    fmi3FMUState saved = NULL, copy = NULL;
    fmi3Byte *bytes;
    static double ya[2000][N_MAX], yb[2000][N_MAX], yr[1000][N_MAX];
    int k, bad;
    double largest = 0.0;

    SAME_TYPE(fmi3GetVersion);
    SAME_TYPE(fmi3SetDebugLogging);
    SAME_TYPE(fmi3InstantiateModelExchange);
    SAME_TYPE(fmi3InstantiateCoSimulation);
    SAME_TYPE(fmi3InstantiateScheduledExecution);
    SAME_TYPE(fmi3FreeInstance);
    SAME_TYPE(fmi3EnterInitializationMode);
    SAME_TYPE(fmi3ExitInitializationMode);
    SAME_TYPE(fmi3EnterEventMode);
    SAME_TYPE(fmi3Terminate);
    SAME_TYPE(fmi3Reset);
    SAME_TYPE(fmi3GetFloat32);
    SAME_TYPE(fmi3GetFloat64);
    SAME_TYPE(fmi3GetInt8);
    SAME_TYPE(fmi3GetUInt8);
    SAME_TYPE(fmi3GetInt16);
    SAME_TYPE(fmi3GetUInt16);
    SAME_TYPE(fmi3GetInt32);
    SAME_TYPE(fmi3GetUInt32);
    SAME_TYPE(fmi3GetInt64);
    SAME_TYPE(fmi3GetUInt64);
    SAME_TYPE(fmi3GetBoolean);
    SAME_TYPE(fmi3GetString);
    SAME_TYPE(fmi3GetBinary);
    SAME_TYPE(fmi3GetClock);
    SAME_TYPE(fmi3SetFloat32);
    SAME_TYPE(fmi3SetFloat64);
    SAME_TYPE(fmi3SetInt8);
    SAME_TYPE(fmi3SetUInt8);
    SAME_TYPE(fmi3SetInt16);
    SAME_TYPE(fmi3SetUInt16);
    SAME_TYPE(fmi3SetInt32);
    SAME_TYPE(fmi3SetUInt32);
    SAME_TYPE(fmi3SetInt64);
    SAME_TYPE(fmi3SetUInt64);
    SAME_TYPE(fmi3SetBoolean);
    SAME_TYPE(fmi3SetString);
    SAME_TYPE(fmi3SetBinary);
    SAME_TYPE(fmi3SetClock);
    SAME_TYPE(fmi3GetNumberOfVariableDependencies);
    SAME_TYPE(fmi3GetVariableDependencies);
    SAME_TYPE(fmi3GetFMUState);
    SAME_TYPE(fmi3SetFMUState);
    SAME_TYPE(fmi3FreeFMUState);
    SAME_TYPE(fmi3SerializedFMUStateSize);
    SAME_TYPE(fmi3SerializeFMUState);
    SAME_TYPE(fmi3DeserializeFMUState);
    SAME_TYPE(fmi3GetDirectionalDerivative);
    SAME_TYPE(fmi3GetAdjointDerivative);
    SAME_TYPE(fmi3EnterConfigurationMode);
    SAME_TYPE(fmi3ExitConfigurationMode);
    SAME_TYPE(fmi3GetIntervalDecimal);
    SAME_TYPE(fmi3GetIntervalFraction);
    SAME_TYPE(fmi3GetShiftDecimal);
    SAME_TYPE(fmi3GetShiftFraction);
    SAME_TYPE(fmi3SetIntervalDecimal);
    SAME_TYPE(fmi3SetIntervalFraction);
    SAME_TYPE(fmi3SetShiftDecimal);
    SAME_TYPE(fmi3SetShiftFraction);
    SAME_TYPE(fmi3EvaluateDiscreteStates);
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
    SAME_TYPE(fmi3EnterStepMode);
    SAME_TYPE(fmi3GetOutputDerivatives);
    SAME_TYPE(fmi3DoStep);
    SAME_TYPE(fmi3ActivateModelPartition);

    if (argc != 8) {
        fprintf(stderr,
                "usage: host3 LIBRARY TOKEN VR_ETA_1 VR_FIRST_OUTPUT N_OUTPUTS VR_ZETA "
                "VR_SOURCE\n");
        return 2;
    }
    token = argv[2];
    vr_eta = (unsigned)atoi(argv[3]);
    vr_out = (unsigned)atoi(argv[4]);
    n_out = (size_t)atoi(argv[5]);
    vr_zeta = (unsigned)atoi(argv[6]);
    vr_source = (unsigned)atoi(argv[7]);
    if (n_out > N_MAX) {
        return 2;
    }
    lib = library_open(argv[1]);
    if (!lib) {
        return 2;
    }
    LOAD_FMI3(lib, api, GetVersion);
    LOAD_FMI3(lib, api, InstantiateCoSimulation);
    LOAD_FMI3(lib, api, InstantiateModelExchange);
    LOAD_FMI3(lib, api, InstantiateScheduledExecution);
    LOAD_FMI3(lib, api, FreeInstance);
    LOAD_FMI3(lib, api, EnterInitializationMode);
    LOAD_FMI3(lib, api, ExitInitializationMode);
    LOAD_FMI3(lib, api, Terminate);
    LOAD_FMI3(lib, api, Reset);
    LOAD_FMI3(lib, api, GetFloat64);
    LOAD_FMI3(lib, api, SetFloat64);
    LOAD_FMI3(lib, api, GetInt64);
    LOAD_FMI3(lib, api, SetInt64);
    LOAD_FMI3(lib, api, GetFMUState);
    LOAD_FMI3(lib, api, SetFMUState);
    LOAD_FMI3(lib, api, FreeFMUState);
    LOAD_FMI3(lib, api, SerializedFMUStateSize);
    LOAD_FMI3(lib, api, SerializeFMUState);
    LOAD_FMI3(lib, api, DeserializeFMUState);
    LOAD_FMI3(lib, api, DoStep);
    LOAD_FMI3(lib, api, GetDirectionalDerivative);
    LOAD_FMI3(lib, api, GetAdjointDerivative);
    LOAD_FMI3(lib, api, GetClock);
    LOAD_FMI3(lib, api, EnterEventMode);
    LOAD_FMI3(lib, api, GetContinuousStates);
    if (failures) {
        return 1;
    }
    CHECK(strcmp(api.GetVersion(), fmi3Version) == 0, "version %s", api.GetVersion());

    /* wrong tokens, Scheduled Execution: NULL with a log line; Model Exchange is offered */
    k = errors_logged;
    CHECK(instantiate(&api, "x", "{wrong}") == NULL, "a wrong token is accepted");
    CHECK(api.InstantiateModelExchange("x", "{wrong}", NULL, fmi3False, fmi3False, NULL,
                                       logger3) == NULL,
          "a wrong token is accepted in Model Exchange");
    CHECK(api.InstantiateScheduledExecution("x", token, NULL, fmi3False, fmi3False, NULL, logger3,
                                            NULL, NULL, NULL) == NULL,
          "Scheduled Execution is accepted");
    CHECK(errors_logged == k + 3, "no log line for a rejected instantiation");
    {
        fmi3Instance me =
            api.InstantiateModelExchange("m", token, NULL, fmi3False, fmi3False, NULL, logger3);
        CHECK(me != NULL, "Model Exchange is refused");
        if (me) {
            api.FreeInstance(me);
        }
    }

    /* two instances side by side; b sees twice the irregularity of a */
    a = start(&api, "a", token, vr_eta, 1e-3);
    b = start(&api, "b", token, vr_eta, 2e-3);
    if (!a || !b) {
        return 1;
    }
    run(&api, a, vr_eta, vr_out, n_out, 1e-3, 0, 1000, ya);
    run(&api, b, vr_eta, vr_out, n_out, 2e-3, 0, 1000, yb);
    bad = 0;
    for (k = 0; k < 1000; k++) {
        for (i = 0; i < n_out; i++) {
            double scale = fabs(ya[k][i]) + 1e-12;
            if (fabs(yb[k][i] - 2.0 * ya[k][i]) > 1e-9 * scale + 1e-15) {
                bad++;
            }
            if (fabs(ya[k][i]) > largest && i == 0) {
                largest = fabs(ya[k][i]);
            }
        }
    }
    CHECK(bad == 0, "%d outputs are not linear in the input", bad);
    print_digest("outputs of a, steps 1-1000:", digest_rows(ya[0], 1000, N_MAX, n_out));
    print_digest("outputs of b, steps 1-1000:", digest_rows(yb[0], 1000, N_MAX, n_out));
    print_bits("outputs of a after step 1000:", ya[999], n_out);
    CHECK(largest > 1e-3, "the carbody does not move (|acc_C| <= %g)", largest);

    /* the directional and adjoint derivatives of acc_C by eta_1 agree */
    {
        fmi3ValueReference u = vr_out, kn = vr_eta;
        fmi3Float64 one = 1.0, dir = 0.0, adj = 0.0;
        CHECK(api.GetDirectionalDerivative(a, &u, 1, &kn, 1, &one, 1, &dir, 1) == fmi3OK,
              "directional derivative");
        CHECK(api.GetAdjointDerivative(a, &u, 1, &kn, 1, &one, 1, &adj, 1) == fmi3OK,
              "adjoint derivative");
        CHECK(dir == adj && dir != 0.0, "directional %g, adjoint %g", dir, adj);
        printf("d acc_C / d eta_1: ");
        print_hex64(bits_of(dir));
        printf("\n");
    }

    /* save a, serialize it, continue, restore, replay: bit-identical */
    CHECK(api.GetFMUState(a, &saved) == fmi3OK && saved != NULL, "get state");
    CHECK(api.SerializedFMUStateSize(a, saved, &size) == fmi3OK && size > 0, "size");
    bytes = malloc(size);
    CHECK(api.SerializeFMUState(a, saved, bytes, size) == fmi3OK, "serialize");
    printf("serialized state of a: %lu bytes, ", (unsigned long)size);
    print_digest("FNV-1a", fnv1a(FNV_OFFSET, bytes, size));
    run(&api, a, vr_eta, vr_out, n_out, 1e-3, 1000, 1000, ya);
    print_digest("outputs of a, steps 1001-2000:", digest_rows(ya[0], 1000, N_MAX, n_out));
    CHECK(api.SetFMUState(a, saved) == fmi3OK, "set state");
    run(&api, a, vr_eta, vr_out, n_out, 1e-3, 1000, 1000, yr);
    CHECK(memcmp(ya, yr, sizeof yr) == 0, "a replay after fmi3SetFMUState differs");

    /* the serialized state of a, restored into b, gives a's results exactly */
    CHECK(api.DeserializeFMUState(b, bytes, size, &copy) == fmi3OK, "deserialize");
    CHECK(api.SetFMUState(b, copy) == fmi3OK, "set a's state into b");
    run(&api, b, vr_eta, vr_out, n_out, 1e-3, 1000, 1000, yr);
    CHECK(memcmp(ya, yr, sizeof yr) == 0, "b restored from a's bytes differs from a");

    /* error paths: corrupt bytes, output set, fixed parameter, wrong time, what is not
     * offered; then recovery */
    {
        fmi3FMUState none = NULL;
        fmi3ValueReference out_vr = vr_out, zeta_vr = vr_zeta, source_vr = vr_source;
        fmi3Float64 v = 1.0, nan = NAN, before, after, x;
        fmi3Int64 random = 4, source = 0;
        fmi3Clock clock;
        k = errors_logged;
        bytes[size / 2] ^= 0x10;
        CHECK(api.DeserializeFMUState(b, bytes, size, &none) == fmi3Error && none == NULL,
              "corrupt bytes accepted");
        CHECK(api.DeserializeFMUState(b, bytes, size / 2, &none) == fmi3Error, "truncated");
        CHECK(api.SetFMUState(b, copy) == fmi3OK, "recover b");
        CHECK(api.SetFloat64(a, &out_vr, 1, &v, 1) == fmi3Error, "an output was set");
        CHECK(api.SetFMUState(a, saved) == fmi3OK, "recover a");
        CHECK(api.GetFloat64(a, &zeta_vr, 1, &before, 1) == fmi3OK, "read zeta");
        CHECK(api.SetFloat64(a, &zeta_vr, 1, &nan, 1) == fmi3Error, "NaN zeta accepted");
        CHECK(api.GetFloat64(a, &zeta_vr, 1, &after, 1) == fmi3OK && after == before,
              "a rejected value was stored");
        CHECK(api.SetFMUState(a, saved) == fmi3OK, "recover a after the NaN");
        CHECK(api.SetInt64(a, &source_vr, 1, &random, 1) == fmi3Error,
              "track.source set after initialization");
        CHECK(api.SetFMUState(a, saved) == fmi3OK, "recover a after track.source");
        CHECK(api.GetInt64(a, &source_vr, 1, &source, 1) == fmi3OK && source == 1,
              "track.source is %d", (int)source);
        CHECK(step(&api, a, 0.5) == fmi3Error, "a step at the wrong time");
        CHECK(step(&api, a, 1.0) == fmi3Error, "a step in the error state");
        CHECK(api.SetFMUState(a, saved) == fmi3OK, "recover a again");
        CHECK(api.GetClock(a, &out_vr, 1, &clock) == fmi3Error, "a clock was read");
        CHECK(api.SetFMUState(a, saved) == fmi3OK, "recover a after the clock");
        CHECK(api.EnterEventMode(a) == fmi3Error, "Event Mode entered");
        CHECK(api.SetFMUState(a, saved) == fmi3OK, "recover a after Event Mode");
        CHECK(api.GetContinuousStates(a, &x, 1) == fmi3Error, "Model Exchange states read");
        CHECK(api.SetFMUState(a, saved) == fmi3OK, "recover a after Model Exchange");
        CHECK(step(&api, a, 1.0) == fmi3OK, "a step after recovery");
        CHECK(errors_logged == k + 10, "error paths without log lines (%d)", errors_logged - k);
        CHECK(step(&api, NULL, 0.0) == fmi3Error, "NULL instance");
    }

    CHECK(api.FreeFMUState(a, &saved) == fmi3OK && saved == NULL, "free state");
    CHECK(api.FreeFMUState(b, &copy) == fmi3OK && copy == NULL, "free copy");
    CHECK(api.Terminate(a) == fmi3OK, "terminate a");
    CHECK(api.Reset(b) == fmi3OK, "reset b");
    api.FreeInstance(a);
    api.FreeInstance(b);
    free(bytes);
    library_close(lib);
    return summary("host3");
}
