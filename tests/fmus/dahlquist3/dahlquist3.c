/*
 * Dahlquist3: the Dahlquist test FMU of ../dahlquist as FMI 3.0 Co-Simulation, written for
 * the harness's FMI 3.0 import tests.
 *
 * Model: x' = -k x, x(t0) = x0, advanced over each communication step h exactly,
 * x(t + h) = x(t) exp(-k h), or (euler_substeps = n > 0) by n explicit Euler steps of h / n.
 *
 * Variables (value references unique, as FMI 3.0 requires):
 *   0 time            Float64  independent
 *   1 x               Float64  output     percent / 100 times the solution (negated if negate)
 *   2 der_x           Float64  output     -k times the output x
 *   3 k               Float64  parameter  fixed, start 1, min 0, unit 1/s
 *   4 x0              Float64  parameter  fixed, start 1
 *   5 stop_after      Float64  parameter  fixed, start 0, min 0, unit s
 *   6 negate          Boolean  parameter  fixed, start false
 *   7 euler_substeps  Int32    parameter  fixed, start 0, min 0
 *   8 step_count      Int32    output     communication steps completed
 *   9 percent         UInt8    parameter  fixed, start 100
 *  10 x_single        Float32  output     the output x rounded to single precision
 *
 * When stop_after > 0 and a step would pass it, the FMU advances to stop_after exactly and
 * fmi3DoStep returns fmi3OK with terminateSimulation = true and lastSuccessfulTime =
 * stop_after.
 *
 * The FMI 3.0 types and the signatures are declared here, minimally, from the text of the
 * standard. Every function of the standard is exported (an importer may resolve them all);
 * those outside Co-Simulation's basic use log an error and return fmi3Error. All state lives
 * in the instance.
 *
 * Build: gcc -shared -fPIC -O2 -o Dahlquist3.so dahlquist3.c -lm
 */

#include <math.h>
#include <stdarg.h>
#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#if defined(_WIN32)
#define FMI3_EXPORT __declspec(dllexport)
#else
#define FMI3_EXPORT __attribute__((visibility("default")))
#endif

typedef void *fmi3Instance;
typedef void *fmi3InstanceEnvironment;
typedef uint32_t fmi3ValueReference;
typedef double fmi3Float64;
typedef float fmi3Float32;
typedef bool fmi3Boolean;
typedef const char *fmi3String;
typedef enum { fmi3OK, fmi3Warning, fmi3Discard, fmi3Error, fmi3Fatal } fmi3Status;
typedef void (*fmi3LogMessageCallback)(fmi3InstanceEnvironment instanceEnvironment,
                                       fmi3Status status, fmi3String category,
                                       fmi3String message);

/* Must equal the instantiationToken of modelDescription.xml. */
#define MODEL_TOKEN "{0c6f3e52-8a1d-4e27-b5c9-3f4d2a1b7e60}"

enum {
    VR_TIME = 0, VR_X, VR_DER_X, VR_K, VR_X0, VR_STOP_AFTER, VR_NEGATE, VR_EULER_SUBSTEPS,
    VR_STEP_COUNT, VR_PERCENT, VR_X_SINGLE
};

typedef enum { INSTANTIATED, INITIALIZATION, STEPPING, TERMINATED } Phase;

typedef struct {
    fmi3InstanceEnvironment environment;
    fmi3LogMessageCallback logger;
    bool logging_on;
    Phase phase;
    double k, x0, stop_after;
    bool negate;
    int32_t euler_substeps;
    uint8_t percent;
    double start_time, time, x;
    int32_t step_count;
    bool ended;
} Instance;

static void log_error(Instance *instance, const char *format, ...) {
    char text[512];
    va_list arguments;
    if (instance == NULL || instance->logger == NULL) return;
    va_start(arguments, format);
    vsnprintf(text, sizeof text, format, arguments);
    va_end(arguments);
    instance->logger(instance->environment, fmi3Error, "logStatusError", text);
}

static void set_start_values(Instance *instance) {
    instance->k = 1.0;
    instance->x0 = 1.0;
    instance->stop_after = 0.0;
    instance->negate = false;
    instance->euler_substeps = 0;
    instance->percent = 100;
    instance->start_time = 0.0;
    instance->time = 0.0;
    instance->x = 1.0;
    instance->step_count = 0;
    instance->ended = false;
    instance->phase = INSTANTIATED;
}

static double output_x(const Instance *instance) {
    double value = (instance->phase == INSTANTIATED || instance->phase == INITIALIZATION)
                       ? instance->x0 : instance->x;
    value = value * instance->percent / 100.0;
    return instance->negate ? -value : value;
}

static void advance(Instance *instance, double h) {
    if (instance->euler_substeps > 0) {
        double sub_step = h / instance->euler_substeps;
        int32_t i;
        for (i = 0; i < instance->euler_substeps; i++) instance->x += sub_step * (-instance->k * instance->x);
    } else {
        instance->x *= exp(-instance->k * h);
    }
}

static int same_time(double a, double b) {
    double scale = fabs(a) > fabs(b) ? fabs(a) : fabs(b);
    return fabs(a - b) <= 1e-9 * (scale > 1.0 ? scale : 1.0);
}

/* A get or set call's arrays: one value per reference (every variable is a scalar). */
static int arrays_fit(Instance *instance, const char *call, const fmi3ValueReference vr[],
                      size_t nvr, const void *values, size_t nValues) {
    if (instance == NULL) return 0;
    if (nvr > 0 && (vr == NULL || values == NULL)) {
        log_error(instance, "%s: the value reference or value array is NULL", call);
        return 0;
    }
    if (nValues != nvr) {
        log_error(instance, "%s: %zu values for %zu scalar variables", call, nValues, nvr);
        return 0;
    }
    return 1;
}

static int settable(Instance *instance, const char *call, fmi3ValueReference vr) {
    if (instance->phase == INSTANTIATED || instance->phase == INITIALIZATION) return 1;
    log_error(instance, "%s: value reference %u is a fixed parameter, settable only before "
              "initialisation ends", call, vr);
    return 0;
}

static fmi3Status wrong_reference(Instance *instance, const char *call, fmi3ValueReference vr) {
    log_error(instance, "%s: value reference %u is not a variable of this type that may be used "
              "so", call, vr);
    return fmi3Error;
}

FMI3_EXPORT const char *fmi3GetVersion(void) { return "3.0"; }

FMI3_EXPORT fmi3Status fmi3SetDebugLogging(fmi3Instance instance, fmi3Boolean loggingOn,
                                           size_t nCategories, const fmi3String categories[]) {
    (void)nCategories;
    (void)categories;
    if (instance == NULL) return fmi3Error;
    ((Instance *)instance)->logging_on = loggingOn;
    return fmi3OK;
}

FMI3_EXPORT fmi3Instance fmi3InstantiateCoSimulation(
    fmi3String instanceName, fmi3String instantiationToken, fmi3String resourcePath,
    fmi3Boolean visible, fmi3Boolean loggingOn, fmi3Boolean eventModeUsed,
    fmi3Boolean earlyReturnAllowed, const fmi3ValueReference requiredIntermediateVariables[],
    size_t nRequiredIntermediateVariables, fmi3InstanceEnvironment instanceEnvironment,
    fmi3LogMessageCallback logMessage, void *intermediateUpdate) {
    Instance probe = {0};
    Instance *instance;
    (void)resourcePath;
    (void)visible;
    (void)earlyReturnAllowed;
    (void)requiredIntermediateVariables;
    (void)intermediateUpdate;
    probe.environment = instanceEnvironment;
    probe.logger = logMessage;
    if (instanceName == NULL || instanceName[0] == '\0') {
        log_error(&probe, "fmi3InstantiateCoSimulation: the instance name is missing or empty");
        return NULL;
    }
    if (instantiationToken == NULL || strcmp(instantiationToken, MODEL_TOKEN) != 0) {
        log_error(&probe, "fmi3InstantiateCoSimulation: wrong instantiation token %s; this "
                  "binary is %s", instantiationToken != NULL ? instantiationToken : "(null)",
                  MODEL_TOKEN);
        return NULL;
    }
    if (eventModeUsed || nRequiredIntermediateVariables > 0) {
        log_error(&probe, "fmi3InstantiateCoSimulation: this FMU has no event mode and no "
                  "intermediate variables");
        return NULL;
    }
    instance = (Instance *)calloc(1, sizeof(Instance));
    if (instance == NULL) return NULL;
    instance->environment = instanceEnvironment;
    instance->logger = logMessage;
    instance->logging_on = loggingOn;
    set_start_values(instance);
    return instance;
}

FMI3_EXPORT fmi3Instance fmi3InstantiateModelExchange(fmi3String instanceName,
    fmi3String instantiationToken, fmi3String resourcePath, fmi3Boolean visible,
    fmi3Boolean loggingOn, fmi3InstanceEnvironment instanceEnvironment,
    fmi3LogMessageCallback logMessage) {
    Instance probe = {0};
    (void)instanceName;
    (void)instantiationToken;
    (void)resourcePath;
    (void)visible;
    (void)loggingOn;
    probe.environment = instanceEnvironment;
    probe.logger = logMessage;
    log_error(&probe, "fmi3InstantiateModelExchange: this FMU is Co-Simulation only");
    return NULL;
}

FMI3_EXPORT fmi3Instance fmi3InstantiateScheduledExecution(fmi3String instanceName,
    fmi3String instantiationToken, fmi3String resourcePath, fmi3Boolean visible,
    fmi3Boolean loggingOn, fmi3InstanceEnvironment instanceEnvironment,
    fmi3LogMessageCallback logMessage, void *clockUpdate, void *lockPreemption,
    void *unlockPreemption) {
    Instance probe = {0};
    (void)instanceName;
    (void)instantiationToken;
    (void)resourcePath;
    (void)visible;
    (void)loggingOn;
    (void)clockUpdate;
    (void)lockPreemption;
    (void)unlockPreemption;
    probe.environment = instanceEnvironment;
    probe.logger = logMessage;
    log_error(&probe, "fmi3InstantiateScheduledExecution: this FMU is Co-Simulation only");
    return NULL;
}

FMI3_EXPORT void fmi3FreeInstance(fmi3Instance instance) { free(instance); }

FMI3_EXPORT fmi3Status fmi3EnterInitializationMode(fmi3Instance c, fmi3Boolean toleranceDefined,
                                                   fmi3Float64 tolerance, fmi3Float64 startTime,
                                                   fmi3Boolean stopTimeDefined,
                                                   fmi3Float64 stopTime) {
    Instance *instance = (Instance *)c;
    (void)toleranceDefined;
    (void)tolerance;
    if (instance == NULL) return fmi3Error;
    if (instance->phase != INSTANTIATED) {
        log_error(instance, "fmi3EnterInitializationMode: not after instantiation or reset");
        return fmi3Error;
    }
    if (!isfinite(startTime) || (stopTimeDefined && !(stopTime >= startTime))) {
        log_error(instance, "fmi3EnterInitializationMode: the start time %.17g and stop time "
                  "%.17g are not an interval", startTime, stopTime);
        return fmi3Error;
    }
    instance->start_time = startTime;
    instance->time = startTime;
    instance->phase = INITIALIZATION;
    return fmi3OK;
}

FMI3_EXPORT fmi3Status fmi3ExitInitializationMode(fmi3Instance c) {
    Instance *instance = (Instance *)c;
    if (instance == NULL) return fmi3Error;
    if (instance->phase != INITIALIZATION) {
        log_error(instance, "fmi3ExitInitializationMode: not in initialization mode");
        return fmi3Error;
    }
    instance->x = instance->x0;
    instance->phase = STEPPING;
    return fmi3OK;
}

FMI3_EXPORT fmi3Status fmi3Terminate(fmi3Instance c) {
    Instance *instance = (Instance *)c;
    if (instance == NULL) return fmi3Error;
    if (instance->phase != STEPPING) {
        log_error(instance, "fmi3Terminate: not in step mode");
        return fmi3Error;
    }
    instance->phase = TERMINATED;
    return fmi3OK;
}

FMI3_EXPORT fmi3Status fmi3Reset(fmi3Instance c) {
    if (c == NULL) return fmi3Error;
    set_start_values((Instance *)c);
    return fmi3OK;
}

FMI3_EXPORT fmi3Status fmi3GetFloat64(fmi3Instance c, const fmi3ValueReference vr[], size_t nvr,
                                      fmi3Float64 values[], size_t nValues) {
    Instance *instance = (Instance *)c;
    size_t i;
    if (!arrays_fit(instance, "fmi3GetFloat64", vr, nvr, values, nValues)) return fmi3Error;
    for (i = 0; i < nvr; i++) {
        switch (vr[i]) {
        case VR_TIME: values[i] = instance->time; break;
        case VR_X: values[i] = output_x(instance); break;
        case VR_DER_X: values[i] = -instance->k * output_x(instance); break;
        case VR_K: values[i] = instance->k; break;
        case VR_X0: values[i] = instance->x0; break;
        case VR_STOP_AFTER: values[i] = instance->stop_after; break;
        default: return wrong_reference(instance, "fmi3GetFloat64", vr[i]);
        }
    }
    return fmi3OK;
}

FMI3_EXPORT fmi3Status fmi3SetFloat64(fmi3Instance c, const fmi3ValueReference vr[], size_t nvr,
                                      const fmi3Float64 values[], size_t nValues) {
    Instance *instance = (Instance *)c;
    size_t i;
    if (!arrays_fit(instance, "fmi3SetFloat64", vr, nvr, values, nValues)) return fmi3Error;
    for (i = 0; i < nvr; i++) {
        double value = values[i];
        if (vr[i] != VR_K && vr[i] != VR_X0 && vr[i] != VR_STOP_AFTER) {
            return wrong_reference(instance, "fmi3SetFloat64", vr[i]);
        }
        if (!settable(instance, "fmi3SetFloat64", vr[i])) return fmi3Error;
        if (!isfinite(value) || (vr[i] != VR_X0 && value < 0.0)) {
            log_error(instance, "fmi3SetFloat64: %.17g is not allowed for value reference %u",
                      value, vr[i]);
            return fmi3Error;
        }
        if (vr[i] == VR_K) instance->k = value;
        if (vr[i] == VR_X0) instance->x0 = value;
        if (vr[i] == VR_STOP_AFTER) instance->stop_after = value;
    }
    return fmi3OK;
}

FMI3_EXPORT fmi3Status fmi3GetFloat32(fmi3Instance c, const fmi3ValueReference vr[], size_t nvr,
                                      fmi3Float32 values[], size_t nValues) {
    Instance *instance = (Instance *)c;
    size_t i;
    if (!arrays_fit(instance, "fmi3GetFloat32", vr, nvr, values, nValues)) return fmi3Error;
    for (i = 0; i < nvr; i++) {
        if (vr[i] != VR_X_SINGLE) return wrong_reference(instance, "fmi3GetFloat32", vr[i]);
        values[i] = (float)output_x(instance);
    }
    return fmi3OK;
}

FMI3_EXPORT fmi3Status fmi3GetInt32(fmi3Instance c, const fmi3ValueReference vr[], size_t nvr,
                                    int32_t values[], size_t nValues) {
    Instance *instance = (Instance *)c;
    size_t i;
    if (!arrays_fit(instance, "fmi3GetInt32", vr, nvr, values, nValues)) return fmi3Error;
    for (i = 0; i < nvr; i++) {
        if (vr[i] == VR_EULER_SUBSTEPS) values[i] = instance->euler_substeps;
        else if (vr[i] == VR_STEP_COUNT) values[i] = instance->step_count;
        else return wrong_reference(instance, "fmi3GetInt32", vr[i]);
    }
    return fmi3OK;
}

FMI3_EXPORT fmi3Status fmi3SetInt32(fmi3Instance c, const fmi3ValueReference vr[], size_t nvr,
                                    const int32_t values[], size_t nValues) {
    Instance *instance = (Instance *)c;
    size_t i;
    if (!arrays_fit(instance, "fmi3SetInt32", vr, nvr, values, nValues)) return fmi3Error;
    for (i = 0; i < nvr; i++) {
        if (vr[i] != VR_EULER_SUBSTEPS) return wrong_reference(instance, "fmi3SetInt32", vr[i]);
        if (!settable(instance, "fmi3SetInt32", vr[i])) return fmi3Error;
        if (values[i] < 0) {
            log_error(instance, "fmi3SetInt32: euler_substeps = %d is below its minimum 0",
                      values[i]);
            return fmi3Error;
        }
        instance->euler_substeps = values[i];
    }
    return fmi3OK;
}

FMI3_EXPORT fmi3Status fmi3GetUInt8(fmi3Instance c, const fmi3ValueReference vr[], size_t nvr,
                                    uint8_t values[], size_t nValues) {
    Instance *instance = (Instance *)c;
    size_t i;
    if (!arrays_fit(instance, "fmi3GetUInt8", vr, nvr, values, nValues)) return fmi3Error;
    for (i = 0; i < nvr; i++) {
        if (vr[i] != VR_PERCENT) return wrong_reference(instance, "fmi3GetUInt8", vr[i]);
        values[i] = instance->percent;
    }
    return fmi3OK;
}

FMI3_EXPORT fmi3Status fmi3SetUInt8(fmi3Instance c, const fmi3ValueReference vr[], size_t nvr,
                                    const uint8_t values[], size_t nValues) {
    Instance *instance = (Instance *)c;
    size_t i;
    if (!arrays_fit(instance, "fmi3SetUInt8", vr, nvr, values, nValues)) return fmi3Error;
    for (i = 0; i < nvr; i++) {
        if (vr[i] != VR_PERCENT) return wrong_reference(instance, "fmi3SetUInt8", vr[i]);
        if (!settable(instance, "fmi3SetUInt8", vr[i])) return fmi3Error;
        instance->percent = values[i];
    }
    return fmi3OK;
}

FMI3_EXPORT fmi3Status fmi3GetBoolean(fmi3Instance c, const fmi3ValueReference vr[], size_t nvr,
                                      fmi3Boolean values[], size_t nValues) {
    Instance *instance = (Instance *)c;
    size_t i;
    if (!arrays_fit(instance, "fmi3GetBoolean", vr, nvr, values, nValues)) return fmi3Error;
    for (i = 0; i < nvr; i++) {
        if (vr[i] != VR_NEGATE) return wrong_reference(instance, "fmi3GetBoolean", vr[i]);
        values[i] = instance->negate;
    }
    return fmi3OK;
}

FMI3_EXPORT fmi3Status fmi3SetBoolean(fmi3Instance c, const fmi3ValueReference vr[], size_t nvr,
                                      const fmi3Boolean values[], size_t nValues) {
    Instance *instance = (Instance *)c;
    size_t i;
    if (!arrays_fit(instance, "fmi3SetBoolean", vr, nvr, values, nValues)) return fmi3Error;
    for (i = 0; i < nvr; i++) {
        if (vr[i] != VR_NEGATE) return wrong_reference(instance, "fmi3SetBoolean", vr[i]);
        if (!settable(instance, "fmi3SetBoolean", vr[i])) return fmi3Error;
        instance->negate = values[i];
    }
    return fmi3OK;
}

FMI3_EXPORT fmi3Status fmi3DoStep(fmi3Instance c, fmi3Float64 currentCommunicationPoint,
                                  fmi3Float64 communicationStepSize,
                                  fmi3Boolean noSetFMUStatePriorToCurrentPoint,
                                  fmi3Boolean *eventHandlingNeeded,
                                  fmi3Boolean *terminateSimulation, fmi3Boolean *earlyReturn,
                                  fmi3Float64 *lastSuccessfulTime) {
    Instance *instance = (Instance *)c;
    double t = currentCommunicationPoint, h = communicationStepSize;
    (void)noSetFMUStatePriorToCurrentPoint;
    if (instance == NULL || eventHandlingNeeded == NULL || terminateSimulation == NULL ||
        earlyReturn == NULL || lastSuccessfulTime == NULL) {
        return fmi3Error;
    }
    *eventHandlingNeeded = false;
    *terminateSimulation = false;
    *earlyReturn = false;
    *lastSuccessfulTime = instance->time;
    if (instance->phase != STEPPING || instance->ended) {
        log_error(instance, "fmi3DoStep: not in step mode%s",
                  instance->ended ? " (the simulation ended at stop_after)" : "");
        return fmi3Error;
    }
    if (!isfinite(t) || !isfinite(h) || h <= 0.0 || !same_time(t, instance->time)) {
        log_error(instance, "fmi3DoStep: a step of %.17g from %.17g does not follow the FMU's "
                  "time %.17g", h, t, instance->time);
        return fmi3Error;
    }
    if (instance->stop_after > 0.0 && t + h > instance->stop_after &&
        !same_time(t + h, instance->stop_after)) {
        if (instance->time < instance->stop_after) {
            advance(instance, instance->stop_after - instance->time);
            instance->time = instance->stop_after;
        }
        instance->ended = true;
        *terminateSimulation = true;
        *lastSuccessfulTime = instance->time;
        return fmi3OK;
    }
    advance(instance, h);
    instance->time = t + h;
    instance->step_count += 1;
    *lastSuccessfulTime = instance->time;
    return fmi3OK;
}

/* ---- Everything else: refused with a message ----------------------------------------------
 * Each is defined with the standard's first parameter, the instance; an importer that calls
 * one passes its further arguments, which the function does not read (the C calling
 * conventions of every FMI 3.0 platform leave them to the caller). */

#define REFUSED(name)                                                                          \
    FMI3_EXPORT fmi3Status name(fmi3Instance c) {                                              \
        log_error((Instance *)c, "%s is not supported by this FMU", #name);                    \
        return fmi3Error;                                                                      \
    }

REFUSED(fmi3EnterEventMode)
REFUSED(fmi3GetInt8)
REFUSED(fmi3GetInt16)
REFUSED(fmi3GetUInt16)
REFUSED(fmi3GetUInt32)
REFUSED(fmi3GetInt64)
REFUSED(fmi3GetUInt64)
REFUSED(fmi3GetString)
REFUSED(fmi3GetBinary)
REFUSED(fmi3GetClock)
REFUSED(fmi3SetFloat32)
REFUSED(fmi3SetInt8)
REFUSED(fmi3SetInt16)
REFUSED(fmi3SetUInt16)
REFUSED(fmi3SetUInt32)
REFUSED(fmi3SetInt64)
REFUSED(fmi3SetUInt64)
REFUSED(fmi3SetString)
REFUSED(fmi3SetBinary)
REFUSED(fmi3SetClock)
REFUSED(fmi3GetNumberOfVariableDependencies)
REFUSED(fmi3GetVariableDependencies)
REFUSED(fmi3GetFMUState)
REFUSED(fmi3SetFMUState)
REFUSED(fmi3FreeFMUState)
REFUSED(fmi3SerializedFMUStateSize)
REFUSED(fmi3SerializeFMUState)
REFUSED(fmi3DeserializeFMUState)
REFUSED(fmi3GetDirectionalDerivative)
REFUSED(fmi3GetAdjointDerivative)
REFUSED(fmi3EnterConfigurationMode)
REFUSED(fmi3ExitConfigurationMode)
REFUSED(fmi3GetIntervalDecimal)
REFUSED(fmi3GetIntervalFraction)
REFUSED(fmi3GetShiftDecimal)
REFUSED(fmi3GetShiftFraction)
REFUSED(fmi3SetIntervalDecimal)
REFUSED(fmi3SetIntervalFraction)
REFUSED(fmi3SetShiftDecimal)
REFUSED(fmi3SetShiftFraction)
REFUSED(fmi3EvaluateDiscreteStates)
REFUSED(fmi3UpdateDiscreteStates)
REFUSED(fmi3EnterContinuousTimeMode)
REFUSED(fmi3CompletedIntegratorStep)
REFUSED(fmi3SetTime)
REFUSED(fmi3SetContinuousStates)
REFUSED(fmi3GetContinuousStateDerivatives)
REFUSED(fmi3GetEventIndicators)
REFUSED(fmi3GetContinuousStates)
REFUSED(fmi3GetNominalsOfContinuousStates)
REFUSED(fmi3GetNumberOfEventIndicators)
REFUSED(fmi3GetNumberOfContinuousStates)
REFUSED(fmi3EnterStepMode)
REFUSED(fmi3GetOutputDerivatives)
REFUSED(fmi3ActivateModelPartition)
