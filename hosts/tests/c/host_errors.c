/* The error paths of railride from plain C11, for valgrind (hosts/tests/host_c_errors.rs):
 * failed instantiations, every kind of bad call, corrupt serialized states (every
 * truncation, every byte flipped, extensions), calls in the Error state, recovery, and
 * freeing instances and states in the Error state. valgrind must see no invalid access,
 * no uninitialised value and nothing lost.
 *
 * The host tests run it on linux64 (under valgrind), win64 (wine) and aarch64-linux
 * (qemu); it prints the bits of the outputs it checks, the same on every platform.
 *
 * usage: host_errors LIBRARY GUID VR_ETA_1 VR_FIRST_OUTPUT N_OUTPUTS N_VARS
 *
 * N_OUTPUTS Real outputs from VR_FIRST_OUTPUT are read to check that nothing changed;
 * N_VARS is the number of value references (the first unknown one).
 */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fmi2Functions.h"
#include "railride.h"

#include "common.h"

static const fmi2CallbackFunctions no_logger = {NULL, NULL, NULL, NULL, NULL};

typedef struct {
    fmi2InstantiateTYPE *Instantiate;
    fmi2FreeInstanceTYPE *FreeInstance;
    fmi2SetupExperimentTYPE *SetupExperiment;
    fmi2EnterInitializationModeTYPE *EnterInitializationMode;
    fmi2ExitInitializationModeTYPE *ExitInitializationMode;
    fmi2TerminateTYPE *Terminate;
    fmi2ResetTYPE *Reset;
    fmi2GetRealTYPE *GetReal;
    fmi2SetRealTYPE *SetReal;
    fmi2GetIntegerTYPE *GetInteger;
    fmi2GetFMUstateTYPE *GetFMUstate;
    fmi2SetFMUstateTYPE *SetFMUstate;
    fmi2FreeFMUstateTYPE *FreeFMUstate;
    fmi2SerializedFMUstateSizeTYPE *SerializedFMUstateSize;
    fmi2SerializeFMUstateTYPE *SerializeFMUstate;
    fmi2DeSerializeFMUstateTYPE *DeSerializeFMUstate;
    fmi2DoStepTYPE *DoStep;
    fmi2CancelStepTYPE *CancelStep;
    fmi2SetDebugLoggingTYPE *SetDebugLogging;
    fmi2GetStringStatusTYPE *GetStringStatus;
} Api;

#define H 1e-3
#define N_MAX 128

/* An instance stepping with constant inputs, after `steps` steps. */
static fmi2Component running(const Api *api, const char *guid, unsigned vr_eta, int steps) {
    fmi2ValueReference vr = vr_eta;
    fmi2Real eta = 1e-3;
    int k;
    fmi2Component c = api->Instantiate("e", fmi2CoSimulation, guid, "", &callbacks, 0, 0);
    CHECK(c != NULL, "instantiate");
    if (!c) {
        return NULL;
    }
    CHECK(api->SetupExperiment(c, 0, 0.0, 0.0, 1, 100.0) == fmi2OK, "setup");
    CHECK(api->EnterInitializationMode(c) == fmi2OK, "enter");
    CHECK(api->SetReal(c, &vr, 1, &eta) == fmi2OK, "eta");
    CHECK(api->ExitInitializationMode(c) == fmi2OK, "exit");
    for (k = 0; k < steps; k++) {
        CHECK(api->DoStep(c, k * H, H, fmi2True) == fmi2OK, "step %d", k);
    }
    return c;
}

int main(int argc, char **argv) {
    library_t lib;
    Api api;
    const char *guid;
    unsigned vr_eta, vr_out;
    size_t n_vars, n_out, size = 0, len, i;
    fmi2Component c, d;
    fmi2FMUstate saved = NULL, other = NULL, none = NULL;
    fmi2ValueReference vrs[N_MAX], unknown;
    fmi2Real before[N_MAX], after[N_MAX], v = 1.0, nan = NAN;
    fmi2Integer n = 0;
    fmi2Byte *bytes, *bad;
    char *long_location;
    int k, refused;

    if (argc != 7) {
        fprintf(stderr, "usage: host_errors LIBRARY GUID VR_ETA_1 VR_FIRST_OUTPUT N_OUTPUTS "
                        "N_VARS\n");
        return 2;
    }
    guid = argv[2];
    vr_eta = (unsigned)atoi(argv[3]);
    vr_out = (unsigned)atoi(argv[4]);
    n_out = (size_t)atoi(argv[5]);
    n_vars = (size_t)atoi(argv[6]);
    if (n_out > N_MAX) {
        return 2;
    }
    for (i = 0; i < n_out; i++) {
        vrs[i] = (fmi2ValueReference)(vr_out + i);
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
    LOAD_FMI2(lib, api, Reset);
    LOAD_FMI2(lib, api, GetReal);
    LOAD_FMI2(lib, api, SetReal);
    LOAD_FMI2(lib, api, GetInteger);
    LOAD_FMI2(lib, api, GetFMUstate);
    LOAD_FMI2(lib, api, SetFMUstate);
    LOAD_FMI2(lib, api, FreeFMUstate);
    LOAD_FMI2(lib, api, SerializedFMUstateSize);
    LOAD_FMI2(lib, api, SerializeFMUstate);
    LOAD_FMI2(lib, api, DeSerializeFMUstate);
    LOAD_FMI2(lib, api, DoStep);
    LOAD_FMI2(lib, api, CancelStep);
    LOAD_FMI2(lib, api, SetDebugLogging);
    LOAD_FMI2(lib, api, GetStringStatus);
    if (failures) {
        return 1;
    }

    /* failed instantiations: NULL, with a log line where there is a logger */
    k = errors_logged;
    CHECK(api.Instantiate(NULL, fmi2CoSimulation, guid, "", &callbacks, 0, 0) == NULL, "NULL name");
    CHECK(api.Instantiate("x", fmi2CoSimulation, NULL, "", &callbacks, 0, 0) == NULL, "NULL GUID");
    CHECK(api.Instantiate("x", fmi2CoSimulation, "{bad}", "", &callbacks, 0, 0) == NULL, "GUID");
    CHECK(api.Instantiate("x", (fmi2Type)7, guid, "", &callbacks, 0, 0) == NULL, "fmuType");
    CHECK(errors_logged == k + 4, "failed instantiations without log lines");
    CHECK(api.Instantiate("x", fmi2CoSimulation, guid, "", NULL, 0, 0) == NULL, "NULL callbacks");
    CHECK(api.Instantiate("x", fmi2CoSimulation, guid, "", &no_logger, 0, 0) == NULL, "no logger");
    /* a very long resource location is accepted (the FMU needs no resources) */
    long_location = malloc(200001);
    memcpy(long_location, "file:///", 8);
    memset(long_location + 8, 'a', 200000 - 8);
    long_location[200000] = '\0';
    c = api.Instantiate("long", fmi2CoSimulation, guid, long_location, &callbacks, 0, 1);
    free(long_location);
    CHECK(c != NULL, "a long resource location");
    api.FreeInstance(c);

    /* bad calls: each fmi2Error with a log line, then back with fmi2SetFMUstate */
    c = running(&api, guid, vr_eta, 100);
    if (!c) {
        return 1;
    }
    CHECK(api.GetFMUstate(c, &saved) == fmi2OK, "save");
    CHECK(api.GetFMUstate(c, &other) == fmi2OK, "save another");
    CHECK(api.GetReal(c, vrs, n_out, before) == fmi2OK, "read");
    print_digest("outputs after 100 steps:", fnv1a(FNV_OFFSET, before, n_out * sizeof before[0]));
    k = errors_logged;
    refused = 0;
#define REFUSED(call)                                                                      \
    do {                                                                                   \
        CHECK((call) == fmi2Error, "accepted: %s", #call);                                 \
        CHECK(api.DoStep(c, 0.1, H, fmi2True) == fmi2Error, "stepping after: %s", #call);  \
        CHECK(api.GetFMUstate(c, &none) == fmi2Error && none == NULL, "saving after %s",   \
              #call);                                                                      \
        CHECK(api.GetReal(c, vrs, n_out, after) == fmi2OK, "read after %s", #call);       \
        CHECK(memcmp(before, after, n_out * sizeof after[0]) == 0, "changed by %s",       \
              #call);                                                                      \
        CHECK(api.SetFMUstate(c, saved) == fmi2OK, "recover from %s", #call);              \
        refused += 3;                                                                      \
    } while (0)
    REFUSED(api.GetReal(c, NULL, 3, after));
    REFUSED(api.GetReal(c, vrs, 3, NULL));
    REFUSED(api.SetReal(c, NULL, 2, before));
    REFUSED(api.SetReal(c, vrs, 2, NULL));
    REFUSED(api.GetInteger(c, vrs, 1, &n));
    REFUSED(api.SetReal(c, &vr_out, 1, &v));
    unknown = (fmi2ValueReference)n_vars;
    REFUSED(api.SetReal(c, &unknown, 1, &v));
    REFUSED(api.GetReal(c, &unknown, 1, after));
    REFUSED(api.SetReal(c, &vr_eta, 1, &nan));
    REFUSED(api.DoStep(c, 0.1, 0.0, fmi2True));
    REFUSED(api.DoStep(c, 0.1, nan, fmi2True));
    REFUSED(api.DoStep(c, 0.2, H, fmi2True));
    REFUSED(api.DoStep(c, 0.1, 200.0, fmi2True));
    REFUSED(api.EnterInitializationMode(c));
    REFUSED(api.CancelStep(c));
    REFUSED(api.SetFMUstate(c, NULL));
    REFUSED(api.SerializedFMUstateSize(c, NULL, &size));
    REFUSED(api.DeSerializeFMUstate(c, NULL, 10, &none));
    REFUSED(api.SetupExperiment(c, 0, 0.0, nan, 0, 0.0));
    CHECK(errors_logged == k + refused, "bad calls without log lines (%d of %d)",
          errors_logged - k, refused);

    /* corrupt serialized states: every truncation, every byte flipped, extensions */
    CHECK(api.SerializedFMUstateSize(c, saved, &size) == fmi2OK && size > 24, "size");
    bytes = malloc(size);
    bad = malloc(size + 64);
    CHECK(api.SerializeFMUstate(c, saved, bytes, size) == fmi2OK, "serialize");
    printf("serialized state: %lu bytes, ", (unsigned long)size);
    print_digest("FNV-1a", fnv1a(FNV_OFFSET, bytes, size));
    k = errors_logged;
    refused = 0;
    for (len = 0; len < size; len++) {
        memcpy(bad, bytes, len);
        CHECK(api.DeSerializeFMUstate(c, bad, len, &none) == fmi2Error && none == NULL,
              "truncated to %zu", len);
        CHECK(api.DeSerializeFMUstate(c, bad, len, &other) == fmi2Error, "into a state");
        refused += 2;
    }
    for (len = 0; len < size; len++) {
        memcpy(bad, bytes, size);
        bad[len] = (fmi2Byte)(bad[len] ^ 0x5a);
        CHECK(api.DeSerializeFMUstate(c, bad, size, &none) == fmi2Error && none == NULL,
              "byte %zu", len);
        refused++;
    }
    for (len = size + 1; len <= size + 64; len++) {
        memcpy(bad, bytes, size);
        memset(bad + size, 0, len - size);
        CHECK(api.DeSerializeFMUstate(c, bad, len, &none) == fmi2Error && none == NULL,
              "extended to %zu", len);
        refused++;
    }
    CHECK(errors_logged == k + refused, "corrupt states without log lines");
    CHECK(api.GetReal(c, vrs, n_out, after) == fmi2OK &&
              memcmp(before, after, n_out * sizeof after[0]) == 0,
          "a corrupt state changed the instance");
    /* the good bytes, into the existing state, restore */
    CHECK(api.DeSerializeFMUstate(c, bytes, size, &other) == fmi2OK, "good bytes");
    CHECK(api.SetFMUstate(c, other) == fmi2OK, "restore the copy");
    CHECK(api.DoStep(c, 0.1, H, fmi2True) == fmi2OK, "a step after recovery");

    /* logging switched off and on again in the Error state; status queries */
    CHECK(api.CancelStep(c) == fmi2Error, "cancel");
    CHECK(api.SetDebugLogging(c, fmi2True, 0, NULL) == fmi2OK, "logging in Error");
    CHECK(api.SetDebugLogging(c, fmi2False, 0, NULL) == fmi2OK, "logging off in Error");
    CHECK(api.GetStringStatus(c, fmi2PendingStatus, NULL) == fmi2Error, "status in Error");
    CHECK(api.Reset(c) == fmi2OK, "reset from Error");
    CHECK(api.CancelStep(c) == fmi2Error, "cancel");

    /* freeing in the Error state: states first, then the instance */
    CHECK(api.FreeFMUstate(c, &saved) == fmi2OK && saved == NULL, "free a state in Error");
    CHECK(api.FreeFMUstate(c, &other) == fmi2OK && other == NULL, "free another");
    CHECK(api.FreeFMUstate(c, &none) == fmi2OK, "free NULL");
    api.FreeInstance(c);
    api.FreeInstance(NULL);

    /* an instance failing at exit (an invalid vehicle), freed in the Error state; one
     * terminated; one in initialization mode */
    c = api.Instantiate("v", fmi2CoSimulation, guid, NULL, &callbacks, 0, 0);
    CHECK(c != NULL, "instantiate");
    CHECK(api.EnterInitializationMode(c) == fmi2OK, "enter");
    unknown = 0;
    v = -1.0;
    CHECK(api.SetReal(c, &unknown, 1, &v) == fmi2Error, "negative first parameter");
    api.FreeInstance(c);
    c = running(&api, guid, vr_eta, 10);
    d = running(&api, guid, vr_eta, 10);
    CHECK(api.Terminate(c) == fmi2OK, "terminate");
    CHECK(api.DoStep(c, 0.01, H, fmi2True) == fmi2Error, "a step after terminate");
    CHECK(api.Reset(d) == fmi2OK && api.EnterInitializationMode(d) == fmi2OK, "reset");
    api.FreeInstance(c);
    api.FreeInstance(d);

    free(bytes);
    free(bad);
    library_close(lib);
    return summary("host_errors");
}
