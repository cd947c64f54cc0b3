/* A plain C11 FMI 2.0 co-simulation host for railride (the host tests run it under
 * valgrind on linux64, and on win64 under wine and aarch64-linux under qemu). It includes
 * the official FMI 2.0 headers and the generated railride.h, so the generated declarations
 * must agree with the standard's; it loads the library (common.h), runs two instances,
 * saves, serializes and restores states, exercises error paths, and checks results:
 * linearity between the instances and bit-identical replays after a restore. It prints
 * the outputs' and the serialized state's bits, which must be the same on every platform.
 *
 * usage: host LIBRARY GUID VR_ETA_1 VR_FIRST_OUTPUT N_OUTPUTS VR_ZETA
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
    fmi2GetVersionTYPE *GetVersion;
    fmi2GetTypesPlatformTYPE *GetTypesPlatform;
    fmi2InstantiateTYPE *Instantiate;
    fmi2FreeInstanceTYPE *FreeInstance;
    fmi2SetupExperimentTYPE *SetupExperiment;
    fmi2EnterInitializationModeTYPE *EnterInitializationMode;
    fmi2ExitInitializationModeTYPE *ExitInitializationMode;
    fmi2TerminateTYPE *Terminate;
    fmi2ResetTYPE *Reset;
    fmi2GetRealTYPE *GetReal;
    fmi2SetRealTYPE *SetReal;
    fmi2GetFMUstateTYPE *GetFMUstate;
    fmi2SetFMUstateTYPE *SetFMUstate;
    fmi2FreeFMUstateTYPE *FreeFMUstate;
    fmi2SerializedFMUstateSizeTYPE *SerializedFMUstateSize;
    fmi2SerializeFMUstateTYPE *SerializeFMUstate;
    fmi2DeSerializeFMUstateTYPE *DeSerializeFMUstate;
    fmi2DoStepTYPE *DoStep;
    fmi2SetRealInputDerivativesTYPE *SetRealInputDerivatives;
    fmi2GetDirectionalDerivativeTYPE *GetDirectionalDerivative;
} Api;

#define N_MAX 64
#define H 1e-3

static fmi2Component start(const Api *api, const char *name, const char *guid,
                           unsigned vr_eta, double eta0) {
    fmi2ValueReference vr[4];
    fmi2Real eta[4];
    int j;
    fmi2Component c = api->Instantiate(name, fmi2CoSimulation, guid, "file:///tmp", &callbacks,
                                       fmi2False, fmi2False);
    CHECK(c != NULL, "fmi2Instantiate(%s) returned NULL", name);
    if (!c) {
        return NULL;
    }
    CHECK(api->SetupExperiment(c, fmi2False, 0.0, 0.0, fmi2False, 0.0) == fmi2OK, "setup");
    CHECK(api->EnterInitializationMode(c) == fmi2OK, "enter init");
    for (j = 0; j < 4; j++) {
        vr[j] = vr_eta + (unsigned)j;
        eta[j] = eta0;
    }
    CHECK(api->SetReal(c, vr, 4, eta) == fmi2OK, "set initial eta");
    CHECK(api->ExitInitializationMode(c) == fmi2OK, "exit init");
    return c;
}

/* n steps from step index k0 with eta_j(t) = amp * sin(2 pi 1.7 (t - 0.1 j)); outputs
 * after every step go to out[step][output]. */
static void run(const Api *api, fmi2Component c, unsigned vr_eta, unsigned vr_out, size_t n_out,
                double amp, int k0, int n, double (*out)[N_MAX]) {
    fmi2ValueReference vr[4], ovr[N_MAX];
    fmi2Real eta[4];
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
        CHECK(api->SetReal(c, vr, 4, eta) == fmi2OK, "set eta at step %d", k);
        CHECK(api->DoStep(c, t, H, fmi2True) == fmi2OK, "step %d", k);
        CHECK(api->GetReal(c, ovr, n_out, out[k - k0]) == fmi2OK, "outputs at step %d", k);
    }
}

int main(int argc, char **argv) {
    Api api;
    library_t lib;
    const char *guid;
    unsigned vr_eta, vr_out, vr_zeta;
    size_t n_out, i, size = 0;
    fmi2Component a, b;
    fmi2FMUstate saved = NULL, copy = NULL;
    fmi2Byte *bytes;
    static double ya[2000][N_MAX], yb[2000][N_MAX], yr[1000][N_MAX];
    int k, bad;
    double largest = 0.0;

    SAME_TYPE(fmi2GetVersion);
    SAME_TYPE(fmi2Instantiate);
    SAME_TYPE(fmi2DoStep);
    SAME_TYPE(fmi2GetDirectionalDerivative);
    SAME_TYPE(fmi2DeSerializeFMUstate);
    SAME_TYPE(fmi2SetDebugLogging);
    SAME_TYPE(fmi2GetStringStatus);

    if (argc != 7) {
        fprintf(stderr, "usage: host LIBRARY GUID VR_ETA_1 VR_FIRST_OUTPUT N_OUTPUTS VR_ZETA\n");
        return 2;
    }
    guid = argv[2];
    vr_eta = (unsigned)atoi(argv[3]);
    vr_out = (unsigned)atoi(argv[4]);
    n_out = (size_t)atoi(argv[5]);
    vr_zeta = (unsigned)atoi(argv[6]);
    if (n_out > N_MAX) {
        return 2;
    }
    lib = library_open(argv[1]);
    if (!lib) {
        return 2;
    }
    LOAD_FMI2(lib, api, GetVersion);
    LOAD_FMI2(lib, api, GetTypesPlatform);
    LOAD_FMI2(lib, api, Instantiate);
    LOAD_FMI2(lib, api, FreeInstance);
    LOAD_FMI2(lib, api, SetupExperiment);
    LOAD_FMI2(lib, api, EnterInitializationMode);
    LOAD_FMI2(lib, api, ExitInitializationMode);
    LOAD_FMI2(lib, api, Terminate);
    LOAD_FMI2(lib, api, Reset);
    LOAD_FMI2(lib, api, GetReal);
    LOAD_FMI2(lib, api, SetReal);
    LOAD_FMI2(lib, api, GetFMUstate);
    LOAD_FMI2(lib, api, SetFMUstate);
    LOAD_FMI2(lib, api, FreeFMUstate);
    LOAD_FMI2(lib, api, SerializedFMUstateSize);
    LOAD_FMI2(lib, api, SerializeFMUstate);
    LOAD_FMI2(lib, api, DeSerializeFMUstate);
    LOAD_FMI2(lib, api, DoStep);
    LOAD_FMI2(lib, api, SetRealInputDerivatives);
    LOAD_FMI2(lib, api, GetDirectionalDerivative);
    if (failures) {
        return 1;
    }
    CHECK(strcmp(api.GetVersion(), fmi2Version) == 0, "version %s", api.GetVersion());
    CHECK(strcmp(api.GetTypesPlatform(), fmi2TypesPlatform) == 0, "types platform");

    /* wrong GUID and wrong type: NULL with a log line */
    k = errors_logged;
    CHECK(api.Instantiate("x", fmi2CoSimulation, "{wrong}", "", &callbacks, 0, 0) == NULL,
          "a wrong GUID is accepted");
    CHECK(api.Instantiate("x", (fmi2Type)2, guid, "", &callbacks, 0, 0) == NULL,
          "an unknown fmuType is accepted");
    CHECK(errors_logged == k + 2, "no log line for a rejected instantiation");

    /* two instances side by side; b sees twice the irregularity of a */
    a = start(&api, "a", guid, vr_eta, 1e-3);
    b = start(&api, "b", guid, vr_eta, 2e-3);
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

    /* save a, serialize it, continue, restore, replay: bit-identical */
    CHECK(api.GetFMUstate(a, &saved) == fmi2OK && saved != NULL, "get state");
    CHECK(api.SerializedFMUstateSize(a, saved, &size) == fmi2OK && size > 0, "size");
    bytes = malloc(size);
    CHECK(api.SerializeFMUstate(a, saved, bytes, size) == fmi2OK, "serialize");
    printf("serialized state of a: %lu bytes, ", (unsigned long)size);
    print_digest("FNV-1a", fnv1a(FNV_OFFSET, bytes, size));
    run(&api, a, vr_eta, vr_out, n_out, 1e-3, 1000, 1000, ya);
    print_digest("outputs of a, steps 1001-2000:", digest_rows(ya[0], 1000, N_MAX, n_out));
    CHECK(api.SetFMUstate(a, saved) == fmi2OK, "set state");
    run(&api, a, vr_eta, vr_out, n_out, 1e-3, 1000, 1000, yr);
    CHECK(memcmp(ya, yr, sizeof yr) == 0, "a replay after fmi2SetFMUstate differs");

    /* the serialized state of a, restored into b, gives a's results exactly */
    CHECK(api.DeSerializeFMUstate(b, bytes, size, &copy) == fmi2OK, "deserialize");
    CHECK(api.SetFMUstate(b, copy) == fmi2OK, "set a's state into b");
    run(&api, b, vr_eta, vr_out, n_out, 1e-3, 1000, 1000, yr);
    CHECK(memcmp(ya, yr, sizeof yr) == 0, "b restored from a's bytes differs from a");

    /* error paths: corrupt bytes, output set, wrong time; then recovery */
    {
        fmi2FMUstate none = NULL;
        fmi2ValueReference out_vr = vr_out, zeta_vr = vr_zeta;
        fmi2Real v = 1.0, nan = NAN, before, after;
        k = errors_logged;
        bytes[size / 2] ^= 0x10;
        CHECK(api.DeSerializeFMUstate(b, bytes, size, &none) == fmi2Error && none == NULL,
              "corrupt bytes accepted");
        CHECK(api.DeSerializeFMUstate(b, bytes, size / 2, &none) == fmi2Error, "truncated");
        CHECK(api.SetFMUstate(b, copy) == fmi2OK, "recover b");
        CHECK(api.SetReal(a, &out_vr, 1, &v) == fmi2Error, "an output was set");
        CHECK(api.SetFMUstate(a, saved) == fmi2OK, "recover a");
        CHECK(api.GetReal(a, &zeta_vr, 1, &before) == fmi2OK, "read zeta");
        CHECK(api.SetReal(a, &zeta_vr, 1, &nan) == fmi2Error, "NaN zeta accepted");
        CHECK(api.GetReal(a, &zeta_vr, 1, &after) == fmi2OK && after == before,
              "a rejected value was stored");
        CHECK(api.SetFMUstate(a, saved) == fmi2OK, "recover a after the NaN");
        CHECK(api.DoStep(a, 0.5, H, fmi2True) == fmi2Error, "a step at the wrong time");
        CHECK(api.DoStep(a, 1.0, H, fmi2True) == fmi2Error, "a step in the error state");
        CHECK(api.SetFMUstate(a, saved) == fmi2OK, "recover a again");
        CHECK(api.DoStep(a, 1.0, H, fmi2True) == fmi2OK, "a step after recovery");
        CHECK(errors_logged == k + 6, "error paths without log lines (%d)", errors_logged - k);
        CHECK(api.DoStep(NULL, 0.0, H, fmi2True) == fmi2Error, "NULL instance");
    }

    CHECK(api.FreeFMUstate(a, &saved) == fmi2OK && saved == NULL, "free state");
    CHECK(api.FreeFMUstate(b, &copy) == fmi2OK && copy == NULL, "free copy");
    CHECK(api.Terminate(a) == fmi2OK, "terminate a");
    CHECK(api.Reset(b) == fmi2OK, "reset b");
    api.FreeInstance(a);
    api.FreeInstance(b);
    free(bytes);
    library_close(lib);
    return summary("host");
}
