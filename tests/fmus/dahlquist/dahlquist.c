/*
 * Dahlquist: a small FMI 2.0 Co-Simulation FMU, written for the harness's import tests.
 *
 * Model: the Dahlquist test equation
 *
 *     x' = -k x,   x(t0) = x0,
 *
 * advanced over each communication step h either exactly, x(t + h) = x(t) exp(-k h), or
 * (when the Integer parameter euler_substeps = n > 0) by n explicit Euler steps of h / n,
 * x <- x (1 - k h / n), so that both methods have a closed-form answer.
 *
 * Variables (value references are unique over all types):
 *   0 time            Real     independent
 *   1 x               Real     output, continuous     (-x when negate is true)
 *   2 der_x           Real     output, continuous     (-k times the output x)
 *   3 k               Real     parameter, fixed       start 1, min 0, unit 1/s
 *   4 x0              Real     parameter, fixed       start 1
 *   5 stop_after      Real     parameter, fixed       start 0, min 0, unit s
 *   6 negate          Boolean  parameter, fixed       start false
 *   7 euler_substeps  Integer  parameter, fixed       start 0, min 0
 *   8 step_count      Integer  output, discrete       communication steps completed
 *
 * When stop_after > 0 and a step would pass it, the FMU advances to stop_after exactly,
 * returns fmi2Discard, and then reports fmi2Terminated = true and
 * fmi2LastSuccessfulTime = stop_after.
 *
 * The FMI 2.0 types and function signatures below are declared here, minimally, from the
 * text of the standard; no header of the standard is needed. All 34 functions of the common
 * and Co-Simulation interfaces are exported; those this model does not support log an
 * error and return fmi2Error. All state lives in the instance; there are no globals.
 *
 * Build: gcc -shared -fPIC -O2 -o Dahlquist.so dahlquist.c -lm
 */

#include <math.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "../fmi2_types.h"

/* ---- The model ------------------------------------------------------------------------ */

/* Must equal the guid attribute of modelDescription.xml. */
#define MODEL_GUID "{7d3f2a91-5c4e-4b8a-9f06-d1e2c3b4a596}"

enum {
    VR_TIME = 0,
    VR_X = 1,
    VR_DER_X = 2,
    VR_K = 3,
    VR_X0 = 4,
    VR_STOP_AFTER = 5,
    VR_NEGATE = 6,
    VR_EULER_SUBSTEPS = 7,
    VR_STEP_COUNT = 8
};

/* Start values, as in modelDescription.xml. */
#define START_K 1.0
#define START_X0 1.0
#define START_STOP_AFTER 0.0
#define START_NEGATE fmi2False
#define START_EULER_SUBSTEPS 0

/* Where the instance is in the FMI 2.0 Co-Simulation state machine. */
typedef enum {
    PHASE_INSTANTIATED,   /* after fmi2Instantiate or fmi2Reset */
    PHASE_INITIALIZATION, /* between fmi2EnterInitializationMode and fmi2ExitInitializationMode */
    PHASE_STEPPING,       /* slaveInitialized: fmi2DoStep may be called */
    PHASE_STEP_FAILED,    /* fmi2DoStep returned fmi2Discard: the model ended the simulation */
    PHASE_TERMINATED      /* after fmi2Terminate */
} Phase;

/* One instance: its identity, callbacks, parameters and state. */
typedef struct {
    char *instance_name;
    fmi2CallbackFunctions functions; /* a copy: the caller's struct need not outlive the call */
    fmi2Boolean logging_on;
    Phase phase;

    /* parameters */
    double k;
    double x0;
    double stop_after;
    fmi2Boolean negate;
    int euler_substeps;

    /* experiment */
    double start_time;
    int stop_time_defined;
    double stop_time;

    /* state */
    double time;
    double x; /* the solution itself, before negate */
    int step_count;
    double last_successful_time;
    fmi2Boolean terminated; /* the model ended the simulation (stop_after reached) */
} Instance;

/* ---- Helpers ---------------------------------------------------------------------------- */

/* Formats a message and passes it to the environment's logger with a "%s" format, so the
 * text is never interpreted as a format. Errors and discards are always reported; other
 * messages only when logging is on. */
static void log_message(const fmi2CallbackFunctions *functions, fmi2String instance_name,
                        fmi2Boolean logging_on, fmi2Status status, fmi2String category,
                        const char *format, ...) {
    char text[512];
    va_list arguments;
    if (functions == NULL || functions->logger == NULL) return;
    if (status != fmi2Error && status != fmi2Fatal && status != fmi2Discard && !logging_on) return;
    va_start(arguments, format);
    vsnprintf(text, sizeof text, format, arguments);
    va_end(arguments);
    functions->logger(functions->componentEnvironment, instance_name != NULL ? instance_name : "",
                      status, category, "%s", text);
}

#define LOG_ERROR(instance, ...)                                                             \
    log_message(&(instance)->functions, (instance)->instance_name, (instance)->logging_on,   \
                fmi2Error, "logStatusError", __VA_ARGS__)
#define LOG_DISCARD(instance, ...)                                                           \
    log_message(&(instance)->functions, (instance)->instance_name, (instance)->logging_on,   \
                fmi2Discard, "logStatusDiscard", __VA_ARGS__)
#define LOG_CALL(instance, ...)                                                              \
    log_message(&(instance)->functions, (instance)->instance_name, (instance)->logging_on,   \
                fmi2OK, "logCalls", __VA_ARGS__)

static void *allocate(const fmi2CallbackFunctions *functions, size_t count, size_t size) {
    if (functions->allocateMemory != NULL) return functions->allocateMemory(count, size);
    return calloc(count, size);
}

static void release(const fmi2CallbackFunctions *functions, void *object) {
    if (object == NULL) return;
    if (functions->freeMemory != NULL) {
        functions->freeMemory(object);
    } else {
        free(object);
    }
}

/* Puts parameters and state back to their start values (fmi2Instantiate, fmi2Reset). */
static void set_start_values(Instance *instance) {
    instance->k = START_K;
    instance->x0 = START_X0;
    instance->stop_after = START_STOP_AFTER;
    instance->negate = START_NEGATE;
    instance->euler_substeps = START_EULER_SUBSTEPS;
    instance->start_time = 0.0;
    instance->stop_time_defined = 0;
    instance->stop_time = 0.0;
    instance->time = 0.0;
    instance->x = START_X0;
    instance->step_count = 0;
    instance->last_successful_time = 0.0;
    instance->terminated = fmi2False;
    instance->phase = PHASE_INSTANTIATED;
}

/* Before initialisation has finished, x follows x0. */
static double solution(const Instance *instance) {
    if (instance->phase == PHASE_INSTANTIATED || instance->phase == PHASE_INITIALIZATION) {
        return instance->x0;
    }
    return instance->x;
}

/* The output x: the solution, negated when negate is true. */
static double output_x(const Instance *instance) {
    double value = solution(instance);
    return instance->negate ? -value : value;
}

/* Advances x by h, exactly or by explicit Euler sub-steps. */
static void advance(Instance *instance, double h) {
    if (instance->euler_substeps > 0) {
        double sub_step = h / instance->euler_substeps;
        int i;
        for (i = 0; i < instance->euler_substeps; i++) {
            instance->x += sub_step * (-instance->k * instance->x);
        }
    } else {
        instance->x *= exp(-instance->k * h);
    }
}

/* Relative-plus-absolute closeness of two times. */
static int same_time(double a, double b) {
    double scale = fabs(a) > fabs(b) ? fabs(a) : fabs(b);
    return fabs(a - b) <= 1e-9 * (scale > 1.0 ? scale : 1.0);
}

static const char *phase_name(Phase phase) {
    switch (phase) {
    case PHASE_INSTANTIATED: return "instantiated";
    case PHASE_INITIALIZATION: return "initialization mode";
    case PHASE_STEPPING: return "stepping";
    case PHASE_STEP_FAILED: return "step failed (simulation ended)";
    case PHASE_TERMINATED: return "terminated";
    }
    return "unknown";
}

/* Refuses a call made in the wrong phase. */
static int check_phase(Instance *instance, const char *call, int allowed) {
    if (allowed) return 1;
    LOG_ERROR(instance, "%s is not allowed in the state \"%s\"", call, phase_name(instance->phase));
    return 0;
}

/* Checks the arrays of a get/set call. */
static int check_arrays(Instance *instance, const char *call, const fmi2ValueReference vr[],
                        size_t nvr, const void *values) {
    if (nvr > 0 && (vr == NULL || values == NULL)) {
        LOG_ERROR(instance, "%s: the value reference or value array is NULL", call);
        return 0;
    }
    return 1;
}

/* Fixed parameters may be set only before initialisation has finished. */
static int check_parameter_settable(Instance *instance, const char *call, const char *name) {
    if (instance->phase == PHASE_INSTANTIATED || instance->phase == PHASE_INITIALIZATION) return 1;
    LOG_ERROR(instance, "%s: %s is a fixed parameter and cannot be set in the state \"%s\"", call,
              name, phase_name(instance->phase));
    return 0;
}

static fmi2Status unsupported(fmi2Component c, const char *call) {
    Instance *instance = (Instance *)c;
    if (instance != NULL) LOG_ERROR(instance, "%s is not supported by this FMU", call);
    return fmi2Error;
}

/* ---- Inquire version and platform -------------------------------------------------------- */

FMI2_EXPORT const char *fmi2GetTypesPlatform(void) { return "default"; }

FMI2_EXPORT const char *fmi2GetVersion(void) { return "2.0"; }

/* ---- Creation, destruction, logging ------------------------------------------------------ */

FMI2_EXPORT fmi2Status fmi2SetDebugLogging(fmi2Component c, fmi2Boolean loggingOn,
                                           size_t nCategories, const fmi2String categories[]) {
    Instance *instance = (Instance *)c;
    (void)nCategories;
    (void)categories; /* categories only narrow logging; this FMU logs little enough */
    if (instance == NULL) return fmi2Error;
    instance->logging_on = loggingOn;
    return fmi2OK;
}

FMI2_EXPORT fmi2Component fmi2Instantiate(fmi2String instanceName, fmi2Type fmuType,
                                          fmi2String fmuGUID, fmi2String fmuResourceLocation,
                                          const fmi2CallbackFunctions *functions,
                                          fmi2Boolean visible, fmi2Boolean loggingOn) {
    Instance *instance;
    size_t name_length;
    (void)fmuResourceLocation; /* the model needs no resources */
    (void)visible;

    if (functions == NULL) return NULL;
    if (instanceName == NULL || instanceName[0] == '\0') {
        log_message(functions, "", loggingOn, fmi2Error, "logStatusError",
                    "fmi2Instantiate: the instance name is missing or empty");
        return NULL;
    }
    if (fmuType != fmi2CoSimulation) {
        log_message(functions, instanceName, loggingOn, fmi2Error, "logStatusError",
                    "fmi2Instantiate: this FMU supports Co-Simulation only (fmuType %d requested)",
                    (int)fmuType);
        return NULL;
    }
    if (fmuGUID == NULL || strcmp(fmuGUID, MODEL_GUID) != 0) {
        log_message(functions, instanceName, loggingOn, fmi2Error, "logStatusError",
                    "fmi2Instantiate: wrong GUID %s; this binary is %s",
                    fmuGUID != NULL ? fmuGUID : "(null)", MODEL_GUID);
        return NULL;
    }

    instance = (Instance *)allocate(functions, 1, sizeof(Instance));
    if (instance == NULL) {
        log_message(functions, instanceName, loggingOn, fmi2Error, "logStatusError",
                    "fmi2Instantiate: out of memory");
        return NULL;
    }
    memset(instance, 0, sizeof *instance);
    name_length = strlen(instanceName);
    instance->instance_name = (char *)allocate(functions, name_length + 1, 1);
    if (instance->instance_name == NULL) {
        log_message(functions, instanceName, loggingOn, fmi2Error, "logStatusError",
                    "fmi2Instantiate: out of memory");
        release(functions, instance);
        return NULL;
    }
    memcpy(instance->instance_name, instanceName, name_length + 1);
    instance->functions = *functions;
    instance->logging_on = loggingOn;
    set_start_values(instance);
    LOG_CALL(instance, "fmi2Instantiate: %s", instanceName);
    return instance;
}

FMI2_EXPORT void fmi2FreeInstance(fmi2Component c) {
    Instance *instance = (Instance *)c;
    fmi2CallbackFunctions functions;
    if (instance == NULL) return;
    functions = instance->functions;
    release(&functions, instance->instance_name);
    release(&functions, instance);
}

/* ---- Initialisation, termination, reset -------------------------------------------------- */

FMI2_EXPORT fmi2Status fmi2SetupExperiment(fmi2Component c, fmi2Boolean toleranceDefined,
                                           fmi2Real tolerance, fmi2Real startTime,
                                           fmi2Boolean stopTimeDefined, fmi2Real stopTime) {
    Instance *instance = (Instance *)c;
    (void)toleranceDefined;
    (void)tolerance; /* the methods are fixed: no tolerance to honour */
    if (instance == NULL) return fmi2Error;
    if (!check_phase(instance, "fmi2SetupExperiment", instance->phase == PHASE_INSTANTIATED)) {
        return fmi2Error;
    }
    if (!isfinite(startTime) || (stopTimeDefined && !isfinite(stopTime))) {
        LOG_ERROR(instance, "fmi2SetupExperiment: start and stop time must be finite");
        return fmi2Error;
    }
    if (stopTimeDefined && stopTime < startTime) {
        LOG_ERROR(instance, "fmi2SetupExperiment: the stop time %.17g lies before the start time %.17g",
                  stopTime, startTime);
        return fmi2Error;
    }
    instance->start_time = startTime;
    instance->stop_time_defined = stopTimeDefined ? 1 : 0;
    instance->stop_time = stopTime;
    instance->time = startTime;
    instance->last_successful_time = startTime;
    return fmi2OK;
}

FMI2_EXPORT fmi2Status fmi2EnterInitializationMode(fmi2Component c) {
    Instance *instance = (Instance *)c;
    if (instance == NULL) return fmi2Error;
    if (!check_phase(instance, "fmi2EnterInitializationMode",
                     instance->phase == PHASE_INSTANTIATED)) {
        return fmi2Error;
    }
    instance->phase = PHASE_INITIALIZATION;
    return fmi2OK;
}

FMI2_EXPORT fmi2Status fmi2ExitInitializationMode(fmi2Component c) {
    Instance *instance = (Instance *)c;
    if (instance == NULL) return fmi2Error;
    if (!check_phase(instance, "fmi2ExitInitializationMode",
                     instance->phase == PHASE_INITIALIZATION)) {
        return fmi2Error;
    }
    instance->time = instance->start_time;
    instance->x = instance->x0;
    instance->step_count = 0;
    instance->last_successful_time = instance->start_time;
    instance->terminated = fmi2False;
    instance->phase = PHASE_STEPPING;
    return fmi2OK;
}

FMI2_EXPORT fmi2Status fmi2Terminate(fmi2Component c) {
    Instance *instance = (Instance *)c;
    if (instance == NULL) return fmi2Error;
    if (!check_phase(instance, "fmi2Terminate",
                     instance->phase == PHASE_STEPPING || instance->phase == PHASE_STEP_FAILED)) {
        return fmi2Error;
    }
    instance->phase = PHASE_TERMINATED;
    return fmi2OK;
}

FMI2_EXPORT fmi2Status fmi2Reset(fmi2Component c) {
    Instance *instance = (Instance *)c;
    if (instance == NULL) return fmi2Error;
    set_start_values(instance);
    return fmi2OK;
}

/* ---- Getting values ---------------------------------------------------------------------- */

FMI2_EXPORT fmi2Status fmi2GetReal(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                                   fmi2Real value[]) {
    Instance *instance = (Instance *)c;
    size_t i;
    if (instance == NULL) return fmi2Error;
    if (!check_arrays(instance, "fmi2GetReal", vr, nvr, value)) return fmi2Error;
    for (i = 0; i < nvr; i++) {
        switch (vr[i]) {
        case VR_TIME: value[i] = instance->time; break;
        case VR_X: value[i] = output_x(instance); break;
        case VR_DER_X: value[i] = -instance->k * output_x(instance); break;
        case VR_K: value[i] = instance->k; break;
        case VR_X0: value[i] = instance->x0; break;
        case VR_STOP_AFTER: value[i] = instance->stop_after; break;
        default:
            LOG_ERROR(instance, "fmi2GetReal: value reference %u is not a Real variable", vr[i]);
            return fmi2Error;
        }
    }
    return fmi2OK;
}

FMI2_EXPORT fmi2Status fmi2GetInteger(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                                      fmi2Integer value[]) {
    Instance *instance = (Instance *)c;
    size_t i;
    if (instance == NULL) return fmi2Error;
    if (!check_arrays(instance, "fmi2GetInteger", vr, nvr, value)) return fmi2Error;
    for (i = 0; i < nvr; i++) {
        switch (vr[i]) {
        case VR_EULER_SUBSTEPS: value[i] = instance->euler_substeps; break;
        case VR_STEP_COUNT: value[i] = instance->step_count; break;
        default:
            LOG_ERROR(instance, "fmi2GetInteger: value reference %u is not an Integer variable", vr[i]);
            return fmi2Error;
        }
    }
    return fmi2OK;
}

FMI2_EXPORT fmi2Status fmi2GetBoolean(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                                      fmi2Boolean value[]) {
    Instance *instance = (Instance *)c;
    size_t i;
    if (instance == NULL) return fmi2Error;
    if (!check_arrays(instance, "fmi2GetBoolean", vr, nvr, value)) return fmi2Error;
    for (i = 0; i < nvr; i++) {
        switch (vr[i]) {
        case VR_NEGATE: value[i] = instance->negate; break;
        default:
            LOG_ERROR(instance, "fmi2GetBoolean: value reference %u is not a Boolean variable", vr[i]);
            return fmi2Error;
        }
    }
    return fmi2OK;
}

FMI2_EXPORT fmi2Status fmi2GetString(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                                     fmi2String value[]) {
    Instance *instance = (Instance *)c;
    if (instance == NULL) return fmi2Error;
    if (!check_arrays(instance, "fmi2GetString", vr, nvr, value)) return fmi2Error;
    if (nvr > 0) {
        LOG_ERROR(instance, "fmi2GetString: value reference %u: the model has no String variables",
                  vr[0]);
        return fmi2Error;
    }
    return fmi2OK;
}

/* ---- Setting values ---------------------------------------------------------------------- */

FMI2_EXPORT fmi2Status fmi2SetReal(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                                   const fmi2Real value[]) {
    Instance *instance = (Instance *)c;
    size_t i;
    if (instance == NULL) return fmi2Error;
    if (!check_arrays(instance, "fmi2SetReal", vr, nvr, value)) return fmi2Error;
    for (i = 0; i < nvr; i++) {
        double v = value[i];
        switch (vr[i]) {
        case VR_K:
            if (!check_parameter_settable(instance, "fmi2SetReal", "k")) return fmi2Error;
            if (!isfinite(v) || v < 0.0) {
                LOG_ERROR(instance, "fmi2SetReal: k = %.17g is below its minimum 0 or not finite", v);
                return fmi2Error;
            }
            instance->k = v;
            break;
        case VR_X0:
            if (!check_parameter_settable(instance, "fmi2SetReal", "x0")) return fmi2Error;
            if (!isfinite(v)) {
                LOG_ERROR(instance, "fmi2SetReal: x0 = %.17g is not finite", v);
                return fmi2Error;
            }
            instance->x0 = v;
            break;
        case VR_STOP_AFTER:
            if (!check_parameter_settable(instance, "fmi2SetReal", "stop_after")) return fmi2Error;
            if (!isfinite(v) || v < 0.0) {
                LOG_ERROR(instance,
                          "fmi2SetReal: stop_after = %.17g is below its minimum 0 or not finite", v);
                return fmi2Error;
            }
            instance->stop_after = v;
            break;
        case VR_TIME:
        case VR_X:
        case VR_DER_X:
            LOG_ERROR(instance, "fmi2SetReal: value reference %u is not a parameter and cannot be set",
                      vr[i]);
            return fmi2Error;
        default:
            LOG_ERROR(instance, "fmi2SetReal: value reference %u is not a Real variable", vr[i]);
            return fmi2Error;
        }
    }
    return fmi2OK;
}

FMI2_EXPORT fmi2Status fmi2SetInteger(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                                      const fmi2Integer value[]) {
    Instance *instance = (Instance *)c;
    size_t i;
    if (instance == NULL) return fmi2Error;
    if (!check_arrays(instance, "fmi2SetInteger", vr, nvr, value)) return fmi2Error;
    for (i = 0; i < nvr; i++) {
        switch (vr[i]) {
        case VR_EULER_SUBSTEPS:
            if (!check_parameter_settable(instance, "fmi2SetInteger", "euler_substeps")) {
                return fmi2Error;
            }
            if (value[i] < 0) {
                LOG_ERROR(instance, "fmi2SetInteger: euler_substeps = %d is below its minimum 0",
                          value[i]);
                return fmi2Error;
            }
            instance->euler_substeps = value[i];
            break;
        case VR_STEP_COUNT:
            LOG_ERROR(instance, "fmi2SetInteger: step_count is an output and cannot be set");
            return fmi2Error;
        default:
            LOG_ERROR(instance, "fmi2SetInteger: value reference %u is not an Integer variable", vr[i]);
            return fmi2Error;
        }
    }
    return fmi2OK;
}

FMI2_EXPORT fmi2Status fmi2SetBoolean(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                                      const fmi2Boolean value[]) {
    Instance *instance = (Instance *)c;
    size_t i;
    if (instance == NULL) return fmi2Error;
    if (!check_arrays(instance, "fmi2SetBoolean", vr, nvr, value)) return fmi2Error;
    for (i = 0; i < nvr; i++) {
        switch (vr[i]) {
        case VR_NEGATE:
            if (!check_parameter_settable(instance, "fmi2SetBoolean", "negate")) return fmi2Error;
            instance->negate = value[i] ? fmi2True : fmi2False;
            break;
        default:
            LOG_ERROR(instance, "fmi2SetBoolean: value reference %u is not a Boolean variable", vr[i]);
            return fmi2Error;
        }
    }
    return fmi2OK;
}

FMI2_EXPORT fmi2Status fmi2SetString(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                                     const fmi2String value[]) {
    Instance *instance = (Instance *)c;
    if (instance == NULL) return fmi2Error;
    if (!check_arrays(instance, "fmi2SetString", vr, nvr, value)) return fmi2Error;
    if (nvr > 0) {
        LOG_ERROR(instance, "fmi2SetString: value reference %u: the model has no String variables",
                  vr[0]);
        return fmi2Error;
    }
    return fmi2OK;
}

/* ---- FMU state and directional derivatives: not supported -------------------------------- */

FMI2_EXPORT fmi2Status fmi2GetFMUstate(fmi2Component c, fmi2FMUstate *FMUstate) {
    (void)FMUstate;
    return unsupported(c, "fmi2GetFMUstate");
}

FMI2_EXPORT fmi2Status fmi2SetFMUstate(fmi2Component c, fmi2FMUstate FMUstate) {
    (void)FMUstate;
    return unsupported(c, "fmi2SetFMUstate");
}

FMI2_EXPORT fmi2Status fmi2FreeFMUstate(fmi2Component c, fmi2FMUstate *FMUstate) {
    (void)FMUstate;
    return unsupported(c, "fmi2FreeFMUstate");
}

FMI2_EXPORT fmi2Status fmi2SerializedFMUstateSize(fmi2Component c, fmi2FMUstate FMUstate,
                                                  size_t *size) {
    (void)FMUstate;
    (void)size;
    return unsupported(c, "fmi2SerializedFMUstateSize");
}

FMI2_EXPORT fmi2Status fmi2SerializeFMUstate(fmi2Component c, fmi2FMUstate FMUstate,
                                             fmi2Byte serializedState[], size_t size) {
    (void)FMUstate;
    (void)serializedState;
    (void)size;
    return unsupported(c, "fmi2SerializeFMUstate");
}

FMI2_EXPORT fmi2Status fmi2DeSerializeFMUstate(fmi2Component c, const fmi2Byte serializedState[],
                                               size_t size, fmi2FMUstate *FMUstate) {
    (void)serializedState;
    (void)size;
    (void)FMUstate;
    return unsupported(c, "fmi2DeSerializeFMUstate");
}

FMI2_EXPORT fmi2Status fmi2GetDirectionalDerivative(fmi2Component c,
                                                    const fmi2ValueReference vUnknown_ref[],
                                                    size_t nUnknown,
                                                    const fmi2ValueReference vKnown_ref[],
                                                    size_t nKnown, const fmi2Real dvKnown[],
                                                    fmi2Real dvUnknown[]) {
    (void)vUnknown_ref;
    (void)nUnknown;
    (void)vKnown_ref;
    (void)nKnown;
    (void)dvKnown;
    (void)dvUnknown;
    return unsupported(c, "fmi2GetDirectionalDerivative");
}

/* ---- Co-Simulation ----------------------------------------------------------------------- */

FMI2_EXPORT fmi2Status fmi2SetRealInputDerivatives(fmi2Component c, const fmi2ValueReference vr[],
                                                   size_t nvr, const fmi2Integer order[],
                                                   const fmi2Real value[]) {
    (void)vr;
    (void)nvr;
    (void)order;
    (void)value;
    return unsupported(c, "fmi2SetRealInputDerivatives (the model has no inputs)");
}

FMI2_EXPORT fmi2Status fmi2GetRealOutputDerivatives(fmi2Component c, const fmi2ValueReference vr[],
                                                    size_t nvr, const fmi2Integer order[],
                                                    fmi2Real value[]) {
    (void)vr;
    (void)nvr;
    (void)order;
    (void)value;
    return unsupported(c, "fmi2GetRealOutputDerivatives (maxOutputDerivativeOrder is 0)");
}

FMI2_EXPORT fmi2Status fmi2DoStep(fmi2Component c, fmi2Real currentCommunicationPoint,
                                  fmi2Real communicationStepSize,
                                  fmi2Boolean noSetFMUStatePriorToCurrentPoint) {
    Instance *instance = (Instance *)c;
    double t = currentCommunicationPoint;
    double h = communicationStepSize;
    (void)noSetFMUStatePriorToCurrentPoint; /* no FMU state support: nothing to keep */
    if (instance == NULL) return fmi2Error;

    if (instance->phase == PHASE_STEP_FAILED && instance->terminated) {
        LOG_ERROR(instance, "fmi2DoStep: the simulation already ended at t = %.17g (stop_after)",
                  instance->last_successful_time);
        return fmi2Error;
    }
    if (!check_phase(instance, "fmi2DoStep", instance->phase == PHASE_STEPPING)) return fmi2Error;
    if (!isfinite(t) || !isfinite(h) || h <= 0.0) {
        LOG_ERROR(instance, "fmi2DoStep: the step size %.17g must be finite and greater than zero", h);
        return fmi2Error;
    }
    if (!same_time(t, instance->time)) {
        LOG_ERROR(instance,
                  "fmi2DoStep: the communication point %.17g is not the FMU's time %.17g", t,
                  instance->time);
        return fmi2Error;
    }
    if (instance->stop_time_defined && t + h > instance->stop_time &&
        !same_time(t + h, instance->stop_time)) {
        LOG_ERROR(instance, "fmi2DoStep: the step to %.17g would pass the stop time %.17g", t + h,
                  instance->stop_time);
        return fmi2Error;
    }

    /* The model ends the simulation at stop_after: advance to it, no further. */
    if (instance->stop_after > 0.0 && t + h > instance->stop_after &&
        !same_time(t + h, instance->stop_after)) {
        if (instance->time < instance->stop_after) {
            advance(instance, instance->stop_after - instance->time);
            instance->time = instance->stop_after;
        }
        instance->last_successful_time = instance->time;
        instance->terminated = fmi2True;
        instance->phase = PHASE_STEP_FAILED;
        LOG_DISCARD(instance, "fmi2DoStep: stop_after = %.17g reached; the simulation ends at t = %.17g",
                    instance->stop_after, instance->time);
        return fmi2Discard;
    }

    advance(instance, h);
    instance->time = t + h;
    instance->step_count += 1;
    instance->last_successful_time = instance->time;
    return fmi2OK;
}

FMI2_EXPORT fmi2Status fmi2CancelStep(fmi2Component c) {
    return unsupported(c, "fmi2CancelStep (fmi2DoStep never returns fmi2Pending)");
}

/* The status queries: fmi2Discard when the status asked for is not available. */

FMI2_EXPORT fmi2Status fmi2GetStatus(fmi2Component c, const fmi2StatusKind s, fmi2Status *value) {
    Instance *instance = (Instance *)c;
    (void)value;
    if (instance == NULL) return fmi2Error;
    LOG_DISCARD(instance, "fmi2GetStatus: status kind %d is not available (no asynchronous steps)",
                (int)s);
    return fmi2Discard;
}

FMI2_EXPORT fmi2Status fmi2GetRealStatus(fmi2Component c, const fmi2StatusKind s, fmi2Real *value) {
    Instance *instance = (Instance *)c;
    if (instance == NULL) return fmi2Error;
    if (value == NULL) {
        LOG_ERROR(instance, "fmi2GetRealStatus: the value pointer is NULL");
        return fmi2Error;
    }
    if (s == fmi2LastSuccessfulTime) {
        *value = instance->last_successful_time;
        return fmi2OK;
    }
    LOG_DISCARD(instance, "fmi2GetRealStatus: status kind %d is not a Real status", (int)s);
    return fmi2Discard;
}

FMI2_EXPORT fmi2Status fmi2GetIntegerStatus(fmi2Component c, const fmi2StatusKind s,
                                            fmi2Integer *value) {
    Instance *instance = (Instance *)c;
    (void)value;
    if (instance == NULL) return fmi2Error;
    LOG_DISCARD(instance, "fmi2GetIntegerStatus: status kind %d is not an Integer status", (int)s);
    return fmi2Discard;
}

FMI2_EXPORT fmi2Status fmi2GetBooleanStatus(fmi2Component c, const fmi2StatusKind s,
                                            fmi2Boolean *value) {
    Instance *instance = (Instance *)c;
    if (instance == NULL) return fmi2Error;
    if (value == NULL) {
        LOG_ERROR(instance, "fmi2GetBooleanStatus: the value pointer is NULL");
        return fmi2Error;
    }
    if (s == fmi2Terminated) {
        *value = instance->terminated;
        return fmi2OK;
    }
    LOG_DISCARD(instance, "fmi2GetBooleanStatus: status kind %d is not a Boolean status", (int)s);
    return fmi2Discard;
}

FMI2_EXPORT fmi2Status fmi2GetStringStatus(fmi2Component c, const fmi2StatusKind s,
                                           fmi2String *value) {
    Instance *instance = (Instance *)c;
    (void)value;
    if (instance == NULL) return fmi2Error;
    LOG_DISCARD(instance, "fmi2GetStringStatus: status kind %d is not available (no asynchronous steps)",
                (int)s);
    return fmi2Discard;
}
