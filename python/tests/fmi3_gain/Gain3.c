/* Gain3: a small FMI 3.0 Co-Simulation FMU of another make than ours, for the runner's tests
 * (python/tests/test_fmi3_gain.py builds it with the C compiler). In each step y = k·u with
 * the u set before it (no direct feedthrough), steps counts the steps and stepping echoes the
 * Boolean input on; as pythonfmu's controller of test_runner_failures.py, so that the two give
 * the same flight. Errors and warnings go through the logger: k below 0 is refused, a u above
 * 100 is warned about, and from stop_time on fmi3DoStep sets terminateSimulation. The other
 * functions of fmi3Functions.h return fmi3Error. */
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "fmi3PlatformTypes.h"
#include "fmi3FunctionTypes.h"

#define EXPORT __attribute__((visibility("default")))

typedef struct {
    double time, u, k, y, stop_time;
    int32_t steps;
    bool on, stepping;
    float x32;
    char note[256];
} Values;

typedef struct {
    Values v;
    fmi3InstanceEnvironment environment;
    fmi3LogMessageCallback log;
    bool logging;
} Instance;

static void say(Instance *c, fmi3Status status, const char *category, const char *format, ...) {
    char text[512];
    va_list args;
    va_start(args, format);
    vsnprintf(text, sizeof text, format, args);
    va_end(args);
    if (c->log && (c->logging || status != fmi3OK)) c->log(c->environment, status, category, text);
}

EXPORT const char *fmi3GetVersion(void) { return "3.0"; }

EXPORT fmi3Status fmi3SetDebugLogging(fmi3Instance instance, fmi3Boolean on, size_t n, const fmi3String c[]) {
    ((Instance *)instance)->logging = on;
    return fmi3OK;
}

EXPORT fmi3Instance fmi3InstantiateCoSimulation(fmi3String name, fmi3String token, fmi3String resources,
        fmi3Boolean visible, fmi3Boolean logging, fmi3Boolean eventModeUsed, fmi3Boolean earlyReturnAllowed,
        const fmi3ValueReference required[], size_t nRequired, fmi3InstanceEnvironment environment,
        fmi3LogMessageCallback log, fmi3IntermediateUpdateCallback update) {
    Instance *c = calloc(1, sizeof(Instance));
    c->environment = environment;
    c->log = log;
    c->logging = logging;
    if (strcmp(token, "{gain3-1}") != 0 || eventModeUsed || earlyReturnAllowed) {
        say(c, fmi3Error, "logStatusError", "instantiation token %s, eventModeUsed %d, earlyReturnAllowed %d: "
            "expected {gain3-1}, 0, 0", token, eventModeUsed, earlyReturnAllowed);
        free(c);
        return NULL;
    }
    c->v.k = 1.0;
    c->v.on = true;
    c->v.stop_time = 1e9;
    say(c, fmi3OK, "logEvents", "instantiated %s", name);
    return c;
}

EXPORT void fmi3FreeInstance(fmi3Instance instance) { free(instance); }

EXPORT fmi3Status fmi3EnterInitializationMode(fmi3Instance instance, fmi3Boolean toleranceDefined,
        fmi3Float64 tolerance, fmi3Float64 start, fmi3Boolean stopDefined, fmi3Float64 stop) {
    Instance *c = instance;
    c->v.time = start;
    say(c, fmi3OK, "logEvents", "start %g, stop %g (defined %d)", start, stop, stopDefined);
    return fmi3OK;
}

EXPORT fmi3Status fmi3ExitInitializationMode(fmi3Instance instance) { return fmi3OK; }
EXPORT fmi3Status fmi3Terminate(fmi3Instance instance) { return fmi3OK; }

static double *real(Instance *c, fmi3ValueReference vr) {
    switch (vr) {
    case 0: return &c->v.time;
    case 1: return &c->v.u;
    case 2: return &c->v.k;
    case 3: return &c->v.y;
    case 7: return &c->v.stop_time;
    default: return NULL;
    }
}

#define NO_VARIABLE(kind) do { \
    say(c, fmi3Error, "logStatusError", "no " kind " variable has value reference %u", vrs[i]); \
    return fmi3Error; } while (0)

EXPORT fmi3Status fmi3GetFloat64(fmi3Instance instance, const fmi3ValueReference vrs[], size_t n,
        fmi3Float64 values[], size_t nValues) {
    Instance *c = instance;
    for (size_t i = 0; i < n; i++) {
        double *x = real(c, vrs[i]);
        if (!x) NO_VARIABLE("Float64");
        values[i] = *x;
    }
    return fmi3OK;
}

EXPORT fmi3Status fmi3SetFloat64(fmi3Instance instance, const fmi3ValueReference vrs[], size_t n,
        const fmi3Float64 values[], size_t nValues) {
    Instance *c = instance;
    for (size_t i = 0; i < n; i++) {
        double *x = real(c, vrs[i]);
        if (!x || vrs[i] == 0 || vrs[i] == 3) NO_VARIABLE("settable Float64");
        if (vrs[i] == 2 && values[i] < 0.0) {
            say(c, fmi3Error, "logStatusError", "k = %g is below 0 (its range: 0 to inf)", values[i]);
            return fmi3Error;
        }
        *x = values[i];
    }
    return fmi3OK;
}

EXPORT fmi3Status fmi3GetInt32(fmi3Instance instance, const fmi3ValueReference vrs[], size_t n,
        fmi3Int32 values[], size_t nValues) {
    Instance *c = instance;
    for (size_t i = 0; i < n; i++) {
        if (vrs[i] != 4) NO_VARIABLE("Int32");
        values[i] = c->v.steps;
    }
    return fmi3OK;
}

EXPORT fmi3Status fmi3GetBoolean(fmi3Instance instance, const fmi3ValueReference vrs[], size_t n,
        fmi3Boolean values[], size_t nValues) {
    Instance *c = instance;
    for (size_t i = 0; i < n; i++) {
        if (vrs[i] != 5 && vrs[i] != 6) NO_VARIABLE("Boolean");
        values[i] = vrs[i] == 5 ? c->v.on : c->v.stepping;
    }
    return fmi3OK;
}

EXPORT fmi3Status fmi3SetBoolean(fmi3Instance instance, const fmi3ValueReference vrs[], size_t n,
        const fmi3Boolean values[], size_t nValues) {
    Instance *c = instance;
    for (size_t i = 0; i < n; i++) {
        if (vrs[i] != 5) NO_VARIABLE("settable Boolean");
        c->v.on = values[i];
    }
    return fmi3OK;
}

EXPORT fmi3Status fmi3GetString(fmi3Instance instance, const fmi3ValueReference vrs[], size_t n,
        fmi3String values[], size_t nValues) {
    Instance *c = instance;
    for (size_t i = 0; i < n; i++) {
        if (vrs[i] != 8) NO_VARIABLE("String");
        values[i] = c->v.note;
    }
    return fmi3OK;
}

EXPORT fmi3Status fmi3SetString(fmi3Instance instance, const fmi3ValueReference vrs[], size_t n,
        const fmi3String values[], size_t nValues) {
    Instance *c = instance;
    for (size_t i = 0; i < n; i++) {
        if (vrs[i] != 8) NO_VARIABLE("String");
        snprintf(c->v.note, sizeof c->v.note, "%s", values[i]);
    }
    return fmi3OK;
}

EXPORT fmi3Status fmi3GetFloat32(fmi3Instance instance, const fmi3ValueReference vrs[], size_t n,
        fmi3Float32 values[], size_t nValues) {
    Instance *c = instance;
    for (size_t i = 0; i < n; i++) {
        if (vrs[i] != 9) NO_VARIABLE("Float32");
        values[i] = c->v.x32;
    }
    return fmi3OK;
}

EXPORT fmi3Status fmi3DoStep(fmi3Instance instance, fmi3Float64 t, fmi3Float64 h, fmi3Boolean noSetPrior,
        fmi3Boolean *eventHandlingNeeded, fmi3Boolean *terminateSimulation, fmi3Boolean *earlyReturn,
        fmi3Float64 *lastSuccessfulTime) {
    Instance *c = instance;
    *eventHandlingNeeded = *terminateSimulation = *earlyReturn = false;
    if (t + h > c->v.stop_time + 1e-9) {
        say(c, fmi3OK, "logEvents", "stop_time %g reached", c->v.stop_time);
        *terminateSimulation = true;
        *lastSuccessfulTime = t;
        return fmi3OK;
    }
    if (c->v.u > 100.0) say(c, fmi3Warning, "logStatusWarning", "u = %g is above 100", c->v.u);
    c->v.y = c->v.k * c->v.u;
    c->v.steps += 1;
    c->v.stepping = c->v.on;
    c->v.time = t + h;
    *lastSuccessfulTime = c->v.time;
    return fmi3OK;
}

EXPORT fmi3Status fmi3GetFMUState(fmi3Instance instance, fmi3FMUState *state) {
    Values *copy = malloc(sizeof(Values));
    *copy = ((Instance *)instance)->v;
    *state = copy;
    return fmi3OK;
}

EXPORT fmi3Status fmi3SetFMUState(fmi3Instance instance, fmi3FMUState state) {
    ((Instance *)instance)->v = *(Values *)state;
    return fmi3OK;
}

EXPORT fmi3Status fmi3FreeFMUState(fmi3Instance instance, fmi3FMUState *state) {
    free(*state);
    *state = NULL;
    return fmi3OK;
}

/* The rest of fmi3Functions.h: not supported (C lets a function of no parameters be called
 * with any, as these are through the pointers fmpy takes of them). */
#define UNSUPPORTED(name) EXPORT fmi3Status name() { return fmi3Error; }
UNSUPPORTED(fmi3InstantiateModelExchange)
UNSUPPORTED(fmi3InstantiateScheduledExecution)
UNSUPPORTED(fmi3EnterEventMode)
UNSUPPORTED(fmi3Reset)
UNSUPPORTED(fmi3GetInt8) UNSUPPORTED(fmi3GetUInt8) UNSUPPORTED(fmi3GetInt16) UNSUPPORTED(fmi3GetUInt16)
UNSUPPORTED(fmi3GetUInt32) UNSUPPORTED(fmi3GetInt64) UNSUPPORTED(fmi3GetUInt64) UNSUPPORTED(fmi3GetBinary)
UNSUPPORTED(fmi3GetClock) UNSUPPORTED(fmi3SetFloat32) UNSUPPORTED(fmi3SetInt8) UNSUPPORTED(fmi3SetUInt8)
UNSUPPORTED(fmi3SetInt16) UNSUPPORTED(fmi3SetUInt16) UNSUPPORTED(fmi3SetInt32) UNSUPPORTED(fmi3SetUInt32)
UNSUPPORTED(fmi3SetInt64) UNSUPPORTED(fmi3SetUInt64) UNSUPPORTED(fmi3SetBinary) UNSUPPORTED(fmi3SetClock)
UNSUPPORTED(fmi3GetNumberOfVariableDependencies) UNSUPPORTED(fmi3GetVariableDependencies)
UNSUPPORTED(fmi3SerializedFMUStateSize) UNSUPPORTED(fmi3SerializeFMUState) UNSUPPORTED(fmi3DeserializeFMUState)
UNSUPPORTED(fmi3GetDirectionalDerivative) UNSUPPORTED(fmi3GetAdjointDerivative)
UNSUPPORTED(fmi3EnterConfigurationMode) UNSUPPORTED(fmi3ExitConfigurationMode)
UNSUPPORTED(fmi3GetIntervalDecimal) UNSUPPORTED(fmi3GetIntervalFraction) UNSUPPORTED(fmi3GetShiftDecimal)
UNSUPPORTED(fmi3GetShiftFraction) UNSUPPORTED(fmi3SetIntervalDecimal) UNSUPPORTED(fmi3SetIntervalFraction)
UNSUPPORTED(fmi3SetShiftDecimal) UNSUPPORTED(fmi3SetShiftFraction) UNSUPPORTED(fmi3EvaluateDiscreteStates)
UNSUPPORTED(fmi3UpdateDiscreteStates) UNSUPPORTED(fmi3EnterContinuousTimeMode)
UNSUPPORTED(fmi3CompletedIntegratorStep) UNSUPPORTED(fmi3SetTime) UNSUPPORTED(fmi3SetContinuousStates)
UNSUPPORTED(fmi3GetContinuousStateDerivatives) UNSUPPORTED(fmi3GetEventIndicators)
UNSUPPORTED(fmi3GetContinuousStates) UNSUPPORTED(fmi3GetNominalsOfContinuousStates)
UNSUPPORTED(fmi3GetNumberOfEventIndicators) UNSUPPORTED(fmi3GetNumberOfContinuousStates)
UNSUPPORTED(fmi3EnterStepMode) UNSUPPORTED(fmi3GetOutputDerivatives) UNSUPPORTED(fmi3ActivateModelPartition)
