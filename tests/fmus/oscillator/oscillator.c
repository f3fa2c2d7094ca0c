/*
 * Oscillator: a second, model-agnostic FMI 2.0 Co-Simulation test FMU, with nothing of the
 * seat model in it. A mass on a spring and a damper, released from an initial position:
 *
 *     mass x'' + damping x' + stiffness x = 0,   x(0) = position0,  x'(0) = 0.
 *
 * Each communication step is split into RK4 steps of at most max_step seconds, so the
 * trace depends only on the communication grid. Outputs: position, velocity and
 * acceleration (Real) and the number of steps taken (Integer). Built by the tests with gcc.
 *
 * For the tests of a master's robustness the FMU can misbehave, chosen by the environment
 * variable OSCILLATOR_MISBEHAVIOUR when it is instantiated:
 *   error-1-percent   fmi2DoStep returns fmi2Error for about 1 % of the parameter sets
 *   fatal-1-percent   the same with fmi2Fatal
 *   crash-1-percent   for those sets, fmi2DoStep dies of a segmentation fault
 *   abort-1-percent   ... calls abort()
 *   hang-1-percent    ... never returns
 *   fatal             fmi2DoStep returns fmi2Fatal at once
 *   crash, abort, hang  fmi2DoStep dies of a segmentation fault, aborts, or never returns
 *   status-42         fmi2DoStep returns 42, which is no fmi2Status
 *   pending           fmi2DoStep returns fmi2Pending (asynchronous steps were not asked for)
 *   chatty            fmi2DoStep prints to standard output on every step: a line that reads
 *                     like an answer of the harness's worker protocol, numbered as one
 *   fork-hang         fmi2DoStep starts a process that never ends, writes its own process id,
 *                     that process's and its core-dump limit (one per line) to the file
 *                     OSCILLATOR_REPORT names, and never returns
 *   hostile-logger    fmi2DoStep logs with a NULL instance name and category, the status
 *                     fmi2Pending and then 42, a format with a %s whose argument is text
 *                     full of directives, and a %s with no argument at all, then fails
 * Which sets fail is a fixed function (a hash) of mass, stiffness and damping, so a design
 * fails on every run and on every instance. If OSCILLATOR_FREED_AFTER_FATAL names a file,
 * fmi2FreeInstance creates it when called on an instance that returned fmi2Fatal (which the
 * standard forbids). Compiled with -DWITHOUT_DO_STEP, the library lacks fmi2DoStep; compiled
 * with -DMISBEHAVIOUR='"fatal"' (any mode above), it misbehaves so when the variable is unset.
 */
#include <math.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/types.h>
#include <unistd.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "../fmi2_types.h"

#define GUID "{0b7e4c52-3f1a-4d6e-9a8b-5c2d1e0f3a47}"

enum { VR_TIME, VR_MASS, VR_STIFFNESS, VR_DAMPING, VR_POSITION0, VR_MAX_STEP, VR_POSITION,
       VR_VELOCITY, VR_ACCELERATION, VR_STEPS };

typedef struct {
    const fmi2CallbackFunctions *functions;
    char name[128];
    double parameters[6]; /* indexed by value reference; [0] unused */
    double time, position, velocity;
    int steps;
    int initialised;
    fmi2Status failure; /* what a failing parameter set makes fmi2DoStep return, or fmi2OK */
    const char *misbehaviour; /* OSCILLATOR_MISBEHAVIOUR, or "" */
    int returned_fatal;
} Instance;

static void log_error(Instance *instance, const char *format, ...) {
    char message[512];
    va_list arguments;
    va_start(arguments, format);
    vsnprintf(message, sizeof message, format, arguments);
    va_end(arguments);
    if (instance->functions && instance->functions->logger)
        instance->functions->logger(instance->functions->componentEnvironment, instance->name,
                                    fmi2Error, "logError", "%s", message);
}

static double acceleration(const Instance *instance, double position, double velocity) {
    const double *p = instance->parameters;
    return -(p[VR_DAMPING] * velocity + p[VR_STIFFNESS] * position) / p[VR_MASS];
}

static void rk4(Instance *instance, double h) {
    double x = instance->position, v = instance->velocity;
    double k1x = v, k1v = acceleration(instance, x, v);
    double k2x = v + 0.5 * h * k1v, k2v = acceleration(instance, x + 0.5 * h * k1x, v + 0.5 * h * k1v);
    double k3x = v + 0.5 * h * k2v, k3v = acceleration(instance, x + 0.5 * h * k2x, v + 0.5 * h * k2v);
    double k4x = v + h * k3v, k4v = acceleration(instance, x + h * k3x, v + h * k3v);
    instance->position = x + h / 6.0 * (k1x + 2.0 * k2x + 2.0 * k3x + k4x);
    instance->velocity = v + h / 6.0 * (k1v + 2.0 * k2v + 2.0 * k3v + k4v);
    instance->steps += 1;
}

/* Whether this parameter set is one of the about 1 % that fail: FNV-1a over the bytes. */
static int fails(const Instance *instance) {
    unsigned long long hash = 1469598103934665603ULL;
    const unsigned char *bytes = (const unsigned char *)&instance->parameters[VR_MASS];
    for (size_t i = 0; i < 3 * sizeof(double); i++) hash = (hash ^ bytes[i]) * 1099511628211ULL;
    return hash % 100 == 0;
}

static void start(Instance *instance) {
    static const double defaults[6] = {0.0, 2.0, 800.0, 8.0, 0.05, 0.001};
    memcpy(instance->parameters, defaults, sizeof defaults);
    instance->time = 0.0;
    instance->position = defaults[VR_POSITION0];
    instance->velocity = 0.0;
    instance->steps = 0;
    instance->initialised = 0;
}

FMI2_EXPORT const char *fmi2GetTypesPlatform(void) { return "default"; }
FMI2_EXPORT const char *fmi2GetVersion(void) { return "2.0"; }

FMI2_EXPORT fmi2Status fmi2SetDebugLogging(fmi2Component c, fmi2Boolean on, size_t n, const fmi2String categories[]) {
    (void)c; (void)on; (void)n; (void)categories;
    return fmi2OK;
}

FMI2_EXPORT fmi2Component fmi2Instantiate(fmi2String name, fmi2Type type, fmi2String guid, fmi2String location,
                                     const fmi2CallbackFunctions *functions, fmi2Boolean visible,
                                     fmi2Boolean logging) {
    (void)location; (void)visible; (void)logging;
    if (!functions || !name || type != fmi2CoSimulation || !guid || strcmp(guid, GUID) != 0) return NULL;
    Instance *instance = calloc(1, sizeof *instance);
    if (!instance) return NULL;
    instance->functions = functions;
    snprintf(instance->name, sizeof instance->name, "%s", name);
    start(instance);
    const char *misbehaviour = getenv("OSCILLATOR_MISBEHAVIOUR");
#ifdef MISBEHAVIOUR
    if (!misbehaviour) misbehaviour = MISBEHAVIOUR;
#endif
    instance->misbehaviour = misbehaviour ? misbehaviour : "";
    instance->failure = fmi2OK;
    if (misbehaviour && strcmp(misbehaviour, "error-1-percent") == 0) instance->failure = fmi2Error;
    if (misbehaviour && strcmp(misbehaviour, "fatal-1-percent") == 0) instance->failure = fmi2Fatal;
    return instance;
}

FMI2_EXPORT void fmi2FreeInstance(fmi2Component c) {
    Instance *instance = c;
    const char *marker = getenv("OSCILLATOR_FREED_AFTER_FATAL");
    if (instance && instance->returned_fatal && marker) {
        FILE *file = fopen(marker, "w");
        if (file) fclose(file);
    }
    free(c);
}

FMI2_EXPORT fmi2Status fmi2SetupExperiment(fmi2Component c, fmi2Boolean tolerance_defined, fmi2Real tolerance,
                                      fmi2Real start_time, fmi2Boolean stop_defined, fmi2Real stop_time) {
    (void)tolerance_defined; (void)tolerance; (void)stop_defined; (void)stop_time;
    ((Instance *)c)->time = start_time;
    return fmi2OK;
}

FMI2_EXPORT fmi2Status fmi2EnterInitializationMode(fmi2Component c) { (void)c; return fmi2OK; }

FMI2_EXPORT fmi2Status fmi2ExitInitializationMode(fmi2Component c) {
    Instance *instance = c;
    const double *p = instance->parameters;
    if (!(p[VR_MASS] > 0.0) || !(p[VR_MAX_STEP] > 0.0) || p[VR_STIFFNESS] < 0.0 || p[VR_DAMPING] < 0.0) {
        log_error(instance, "mass and max_step must be positive, stiffness and damping not negative");
        return fmi2Error;
    }
    instance->position = p[VR_POSITION0];
    instance->velocity = 0.0;
    instance->initialised = 1;
    return fmi2OK;
}

FMI2_EXPORT fmi2Status fmi2Terminate(fmi2Component c) { (void)c; return fmi2OK; }

FMI2_EXPORT fmi2Status fmi2Reset(fmi2Component c) { start(c); return fmi2OK; }

FMI2_EXPORT fmi2Status fmi2GetReal(fmi2Component c, const fmi2ValueReference vr[], size_t n, fmi2Real value[]) {
    Instance *instance = c;
    for (size_t i = 0; i < n; i++) {
        double position = instance->initialised ? instance->position : instance->parameters[VR_POSITION0];
        double velocity = instance->initialised ? instance->velocity : 0.0;
        switch (vr[i]) {
        case VR_TIME: value[i] = instance->time; break;
        case VR_MASS: case VR_STIFFNESS: case VR_DAMPING: case VR_POSITION0: case VR_MAX_STEP:
            value[i] = instance->parameters[vr[i]]; break;
        case VR_POSITION: value[i] = position; break;
        case VR_VELOCITY: value[i] = velocity; break;
        case VR_ACCELERATION: value[i] = acceleration(instance, position, velocity); break;
        default: log_error(instance, "fmi2GetReal: unknown value reference %u", vr[i]); return fmi2Error;
        }
    }
    return fmi2OK;
}

FMI2_EXPORT fmi2Status fmi2GetInteger(fmi2Component c, const fmi2ValueReference vr[], size_t n, fmi2Integer value[]) {
    Instance *instance = c;
    for (size_t i = 0; i < n; i++) {
        if (vr[i] != VR_STEPS) {
            log_error(instance, "fmi2GetInteger: unknown value reference %u", vr[i]);
            return fmi2Error;
        }
        value[i] = instance->steps;
    }
    return fmi2OK;
}

FMI2_EXPORT fmi2Status fmi2GetBoolean(fmi2Component c, const fmi2ValueReference vr[], size_t n, fmi2Boolean value[]) {
    (void)vr; (void)value;
    if (n == 0) return fmi2OK;
    log_error(c, "fmi2GetBoolean: no Boolean variables");
    return fmi2Error;
}

FMI2_EXPORT fmi2Status fmi2GetString(fmi2Component c, const fmi2ValueReference vr[], size_t n, fmi2String value[]) {
    (void)vr; (void)value;
    if (n == 0) return fmi2OK;
    log_error(c, "fmi2GetString: no String variables");
    return fmi2Error;
}

FMI2_EXPORT fmi2Status fmi2SetReal(fmi2Component c, const fmi2ValueReference vr[], size_t n, const fmi2Real value[]) {
    Instance *instance = c;
    for (size_t i = 0; i < n; i++) {
        if (vr[i] < VR_MASS || vr[i] > VR_MAX_STEP) {
            log_error(instance, "fmi2SetReal: value reference %u is not a parameter", vr[i]);
            return fmi2Error;
        }
        if (instance->initialised) {
            log_error(instance, "fmi2SetReal: the parameters are fixed after initialisation");
            return fmi2Error;
        }
        instance->parameters[vr[i]] = value[i];
    }
    return fmi2OK;
}

FMI2_EXPORT fmi2Status fmi2SetInteger(fmi2Component c, const fmi2ValueReference vr[], size_t n, const fmi2Integer value[]) {
    (void)vr; (void)value;
    if (n == 0) return fmi2OK;
    log_error(c, "fmi2SetInteger: no settable Integer variables");
    return fmi2Error;
}

FMI2_EXPORT fmi2Status fmi2SetBoolean(fmi2Component c, const fmi2ValueReference vr[], size_t n, const fmi2Boolean value[]) {
    (void)vr; (void)value;
    if (n == 0) return fmi2OK;
    log_error(c, "fmi2SetBoolean: no Boolean variables");
    return fmi2Error;
}

FMI2_EXPORT fmi2Status fmi2SetString(fmi2Component c, const fmi2ValueReference vr[], size_t n, const fmi2String value[]) {
    (void)vr; (void)value;
    if (n == 0) return fmi2OK;
    log_error(c, "fmi2SetString: no String variables");
    return fmi2Error;
}

static fmi2Status unsupported(fmi2Component c, const char *call) {
    log_error(c, "%s is not supported", call);
    return fmi2Error;
}

FMI2_EXPORT fmi2Status fmi2GetFMUstate(fmi2Component c, fmi2FMUstate *state) { (void)state; return unsupported(c, "fmi2GetFMUstate"); }
FMI2_EXPORT fmi2Status fmi2SetFMUstate(fmi2Component c, fmi2FMUstate state) { (void)state; return unsupported(c, "fmi2SetFMUstate"); }
FMI2_EXPORT fmi2Status fmi2FreeFMUstate(fmi2Component c, fmi2FMUstate *state) { (void)state; return unsupported(c, "fmi2FreeFMUstate"); }
FMI2_EXPORT fmi2Status fmi2SerializedFMUstateSize(fmi2Component c, fmi2FMUstate state, size_t *size) { (void)state; (void)size; return unsupported(c, "fmi2SerializedFMUstateSize"); }
FMI2_EXPORT fmi2Status fmi2SerializeFMUstate(fmi2Component c, fmi2FMUstate state, fmi2Byte bytes[], size_t size) { (void)state; (void)bytes; (void)size; return unsupported(c, "fmi2SerializeFMUstate"); }
FMI2_EXPORT fmi2Status fmi2DeSerializeFMUstate(fmi2Component c, const fmi2Byte bytes[], size_t size, fmi2FMUstate *state) { (void)bytes; (void)size; (void)state; return unsupported(c, "fmi2DeSerializeFMUstate"); }
FMI2_EXPORT fmi2Status fmi2GetDirectionalDerivative(fmi2Component c, const fmi2ValueReference u[], size_t nu, const fmi2ValueReference z[], size_t nz, const fmi2Real dv[], fmi2Real dz[]) {
    (void)u; (void)nu; (void)z; (void)nz; (void)dv; (void)dz;
    return unsupported(c, "fmi2GetDirectionalDerivative");
}
FMI2_EXPORT fmi2Status fmi2SetRealInputDerivatives(fmi2Component c, const fmi2ValueReference vr[], size_t n, const fmi2Integer order[], const fmi2Real value[]) {
    (void)vr; (void)n; (void)order; (void)value;
    return unsupported(c, "fmi2SetRealInputDerivatives");
}
FMI2_EXPORT fmi2Status fmi2GetRealOutputDerivatives(fmi2Component c, const fmi2ValueReference vr[], size_t n, const fmi2Integer order[], fmi2Real value[]) {
    (void)vr; (void)n; (void)order; (void)value;
    return unsupported(c, "fmi2GetRealOutputDerivatives");
}

/* The misbehaviours of fmi2DoStep that do not depend on the parameters, or fmi2OK. */
static fmi2Status misbehave(Instance *instance) {
    const char *mode = instance->misbehaviour;
    if (strcmp(mode, "fatal") == 0) return fmi2Fatal;
    if (strcmp(mode, "crash") == 0) raise(SIGSEGV);
    if (strcmp(mode, "abort") == 0) abort();
    if (strcmp(mode, "hang") == 0) for (;;) pause();
    if (strcmp(mode, "status-42") == 0) return (fmi2Status)42;
    if (strcmp(mode, "pending") == 0) return fmi2Pending;
    if (strcmp(mode, "hostile-logger") == 0) {
        fmi2CallbackLogger logger = instance->functions->logger;
        void *environment = instance->functions->componentEnvironment;
        logger(environment, NULL, fmi2Pending, NULL, "pending with %s", "no name");
        logger(environment, instance->name, (fmi2Status)42, "logError", "status 42");
        logger(environment, instance->name, fmi2Error, "logError", "%s", "%s %n %x %p");
        logger(environment, instance->name, fmi2Error, "logError", "missing argument: %s%n");
        logger(environment, NULL, fmi2Error, NULL, "last words");
        return fmi2Error;
    }
    return fmi2OK;
}

#ifndef WITHOUT_DO_STEP
FMI2_EXPORT fmi2Status fmi2DoStep(fmi2Component c, fmi2Real current, fmi2Real step, fmi2Boolean no_prior) {
    Instance *instance = c;
    (void)no_prior;
    fmi2Status misbehaviour = misbehave(instance);
    if (misbehaviour != fmi2OK) {
        if (misbehaviour == fmi2Fatal) instance->returned_fatal = 1;
        return misbehaviour;
    }
    if (!instance->initialised || !(step > 0.0)) {
        log_error(instance, "fmi2DoStep: not initialised, or a step of %g s", step);
        return fmi2Error;
    }
    const char *mode = instance->misbehaviour;
    if (strcmp(mode, "fork-hang") == 0) {
        pid_t forked = fork();
        if (forked == 0) for (;;) pause();
        const char *report = getenv("OSCILLATOR_REPORT");
        struct rlimit core;
        getrlimit(RLIMIT_CORE, &core);
        FILE *file = report ? fopen(report, "w") : NULL;
        if (file) {
            fprintf(file, "%ld\n%ld\n%llu\n", (long)getpid(), (long)forked,
                    (unsigned long long)core.rlim_cur);
            fclose(file);
        }
        for (;;) pause();
    }
    if (strcmp(mode, "chatty") == 0) {
        static const char *const forged = "{\"measured\":{\"objective\":0.0,\"violation\":0.0}}";
        printf("%ld %s\n", (long)(current / step) + 1, forged);
        fflush(stdout);
    }
    if (fails(instance)) {
        if (strcmp(mode, "crash-1-percent") == 0) raise(SIGSEGV);
        if (strcmp(mode, "abort-1-percent") == 0) abort();
        if (strcmp(mode, "hang-1-percent") == 0) for (;;) pause();
    }
    if (instance->failure != fmi2OK && fails(instance)) {
        log_error(instance, "fmi2DoStep: this parameter set fails (OSCILLATOR_MISBEHAVIOUR)");
        if (instance->failure == fmi2Fatal) instance->returned_fatal = 1;
        return instance->failure;
    }
    const double max_step = instance->parameters[VR_MAX_STEP];
    const int count = (int)ceil(step / max_step - 1e-9);
    for (int i = 0; i < count; i++) rk4(instance, step / count);
    instance->time = current + step;
    return fmi2OK;
}
#endif

FMI2_EXPORT fmi2Status fmi2CancelStep(fmi2Component c) { return unsupported(c, "fmi2CancelStep"); }

static fmi2Status no_status(fmi2Component c, const char *call) {
    (void)c; (void)call;
    return fmi2Discard;
}
FMI2_EXPORT fmi2Status fmi2GetStatus(fmi2Component c, const fmi2StatusKind s, fmi2Status *value) { (void)s; (void)value; return no_status(c, "fmi2GetStatus"); }
FMI2_EXPORT fmi2Status fmi2GetRealStatus(fmi2Component c, const fmi2StatusKind s, fmi2Real *value) { (void)s; (void)value; return no_status(c, "fmi2GetRealStatus"); }
FMI2_EXPORT fmi2Status fmi2GetIntegerStatus(fmi2Component c, const fmi2StatusKind s, fmi2Integer *value) { (void)s; (void)value; return no_status(c, "fmi2GetIntegerStatus"); }
FMI2_EXPORT fmi2Status fmi2GetBooleanStatus(fmi2Component c, const fmi2StatusKind s, fmi2Boolean *value) { (void)s; (void)value; return no_status(c, "fmi2GetBooleanStatus"); }
FMI2_EXPORT fmi2Status fmi2GetStringStatus(fmi2Component c, const fmi2StatusKind s, fmi2String *value) { (void)s; (void)value; return no_status(c, "fmi2GetStringStatus"); }
