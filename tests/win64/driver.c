/* The lifecycle checks that matter most to an FMU importer, written once for both platforms:
 * built with gcc it loads the linux64 library, built with MinGW-w64 (and run under wine) the
 * win64 DLL. It prints one line per check ("ok ..." or "FAIL ...") and the traces of the
 * seat acceleration as the bits of each double in hex, so that the two platforms' outputs
 * can be compared bit for bit.
 *
 *   driver LIBRARY GUID [--panic-probe]
 *
 * Exit status: 0 when every check passed, 1 otherwise. */
#include <stdarg.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <math.h>

#ifdef _WIN32
#include <windows.h>
typedef HMODULE Library;
static Library open_library(const char *path) { return LoadLibraryA(path); }
static void *symbol(Library library, const char *name) {
    return (void *)GetProcAddress(library, name);
}
#else
#include <dlfcn.h>
typedef void *Library;
static Library open_library(const char *path) { return dlopen(path, RTLD_NOW | RTLD_LOCAL); }
static void *symbol(Library library, const char *name) { return dlsym(library, name); }
#endif

/* The FMI 2.0 types, shared with the C test FMUs; the functions used, as
 * fmi2FunctionTypes.h declares them. */
#include "../fmus/fmi2_types.h"

typedef fmi2Component (*Instantiate)(fmi2String, fmi2Type, fmi2String, fmi2String,
                                     const fmi2CallbackFunctions *, fmi2Boolean, fmi2Boolean);
typedef void (*FreeInstance)(fmi2Component);
typedef fmi2Status (*SetupExperiment)(fmi2Component, fmi2Boolean, fmi2Real, fmi2Real,
                                      fmi2Boolean, fmi2Real);
typedef fmi2Status (*Simple)(fmi2Component);
typedef fmi2Status (*SetReal)(fmi2Component, const fmi2ValueReference *, size_t,
                              const fmi2Real *);
typedef fmi2Status (*GetReal)(fmi2Component, const fmi2ValueReference *, size_t, fmi2Real *);
typedef fmi2Status (*SetInteger)(fmi2Component, const fmi2ValueReference *, size_t,
                                 const fmi2Integer *);
typedef fmi2Status (*DoStep)(fmi2Component, fmi2Real, fmi2Real, fmi2Boolean);
typedef fmi2Status (*GetState)(fmi2Component, fmi2FMUstate *);
typedef fmi2Status (*SetState)(fmi2Component, fmi2FMUstate);
typedef fmi2Status (*FreeState)(fmi2Component, fmi2FMUstate *);
typedef fmi2Status (*SerializedSize)(fmi2Component, fmi2FMUstate, size_t *);
typedef fmi2Status (*Serialize)(fmi2Component, fmi2FMUstate, fmi2Byte *, size_t);
typedef fmi2Status (*Deserialize)(fmi2Component, const fmi2Byte *, size_t, fmi2FMUstate *);
typedef fmi2Status (*SetDebugLogging)(fmi2Component, fmi2Boolean, size_t, const fmi2String *);

static struct {
    Instantiate instantiate;
    FreeInstance free_instance;
    SetupExperiment setup;
    Simple enter_init, exit_init, terminate, reset;
    SetReal set_real;
    GetReal get_real;
    SetInteger set_integer;
    DoStep do_step;
    GetState get_state;
    SetState set_state;
    FreeState free_state;
    SerializedSize serialized_size;
    Serialize serialize;
    Deserialize deserialize;
    SetDebugLogging set_debug_logging;
} fmi;

enum {
    M2 = 7, K2 = 8, C2 = 9, V = 10, SEAT_ACCELERATION = 17, MODEL = 28, ROAD_CLASS = 29,
    SEAT_ACCELERATION_Y = 66
};
#define STEP 0.002
#define STEPS 5000

static int failures = 0;

static void check(int passed, const char *what) {
    printf("%s %s\n", passed ? "ok" : "FAIL", what);
    if (!passed) failures++;
}

static void logger(fmi2ComponentEnvironment environment, fmi2String instance, fmi2Status status,
                   fmi2String category, fmi2String message, ...) {
    (void)environment;
    (void)instance;
    (void)status;
    (void)category;
    (void)message; /* the FMU's messages are not part of the comparison */
}

static const fmi2CallbackFunctions callbacks = {logger, calloc, free, NULL, NULL};

static uint64_t bits(double value) {
    uint64_t word;
    memcpy(&word, &value, sizeof word);
    return word;
}

static fmi2Component instantiate(const char *guid) {
    return fmi.instantiate("driver", fmi2CoSimulation, guid, NULL, &callbacks, 0, 0);
}

/* Sets the Real parameters (or none), initialises, and records the seat acceleration (the
 * lateral one for the full vehicle, which rolls on its two wheel tracks) at every
 * communication point of STEPS steps into `trace` (STEPS + 1 values). */
static int run(fmi2Component c, const fmi2ValueReference *refs, const double *values, size_t n,
               int model, double *trace) {
    fmi2ValueReference seat = model == 3 ? SEAT_ACCELERATION_Y : SEAT_ACCELERATION;
    if (n > 0 && fmi.set_real(c, refs, n, values) != 0) return 0;
    if (model != 0) {
        fmi2ValueReference which[2] = {MODEL, ROAD_CLASS};
        fmi2Integer chosen[2] = {model, 3 /* class C */};
        if (fmi.set_integer(c, which, 2, chosen) != 0) return 0;
    }
    if (fmi.setup(c, 0, 0.0, 0.0, 0 /* no stop time: the state checks step on */, 0.0) != 0)
        return 0;
    if (fmi.enter_init(c) != 0 || fmi.exit_init(c) != 0) return 0;
    if (fmi.get_real(c, &seat, 1, &trace[0]) != 0) return 0;
    for (int i = 0; i < STEPS; i++) {
        if (fmi.do_step(c, i * STEP, STEP, 1) != 0) return 0;
        if (fmi.get_real(c, &seat, 1, &trace[i + 1]) != 0) return 0;
    }
    return 1;
}

static void print_trace(const char *name, const double *trace) {
    double sum = 0.0;
    for (int i = 0; i <= STEPS; i++) sum += trace[i] * trace[i];
    printf("rms %s %.6f\n", name, sqrt(sum / (STEPS + 1)));
    for (int i = 0; i <= STEPS; i++) printf("trace %s %d %016llx\n", name, i,
                                            (unsigned long long)bits(trace[i]));
}

#define LOAD(field, name)                                              \
    do {                                                               \
        *(void **)&fmi.field = symbol(library, name);                  \
        if (fmi.field == NULL) {                                       \
            printf("FAIL the library does not export %s\n", name);     \
            return 1;                                                  \
        }                                                              \
    } while (0)

int main(int argc, char **argv) {
    if (argc < 3) {
        fprintf(stderr, "usage: driver LIBRARY GUID [--panic-probe]\n");
        return 2;
    }
    const char *guid = argv[2];
    int panic_probe = argc > 3 && strcmp(argv[3], "--panic-probe") == 0;
    Library library = open_library(argv[1]);
    if (library == NULL) {
        printf("FAIL cannot load %s\n", argv[1]);
        return 1;
    }
    LOAD(instantiate, "fmi2Instantiate");
    LOAD(free_instance, "fmi2FreeInstance");
    LOAD(setup, "fmi2SetupExperiment");
    LOAD(enter_init, "fmi2EnterInitializationMode");
    LOAD(exit_init, "fmi2ExitInitializationMode");
    LOAD(terminate, "fmi2Terminate");
    LOAD(reset, "fmi2Reset");
    LOAD(set_real, "fmi2SetReal");
    LOAD(get_real, "fmi2GetReal");
    LOAD(set_integer, "fmi2SetInteger");
    LOAD(do_step, "fmi2DoStep");
    LOAD(get_state, "fmi2GetFMUstate");
    LOAD(set_state, "fmi2SetFMUstate");
    LOAD(free_state, "fmi2FreeFMUstate");
    LOAD(serialized_size, "fmi2SerializedFMUstateSize");
    LOAD(serialize, "fmi2SerializeFMUstate");
    LOAD(deserialize, "fmi2DeSerializeFMUstate");
    LOAD(set_debug_logging, "fmi2SetDebugLogging");

    check(instantiate("{00000000-0000-0000-0000-000000000000}") == NULL,
          "an instance with a wrong GUID is refused");
    fmi2Component c = instantiate(guid);
    check(c != NULL, "instantiate with the GUID");
    if (c == NULL) return 1;

    if (panic_probe) {
        /* The probe build panics inside fmi2SetDebugLogging with this category: the panic
         * must be caught in the library, the call return fmi2Error, the instance be in the
         * Error state (fmi2DoStep refused), fmi2Reset bring it back, and this process go on. */
        fmi2String category = "panic-probe";
        static double trace[STEPS + 1];
        check(fmi.setup(c, 0, 0.0, 0.0, 0, 0.0) == 0 && fmi.enter_init(c) == 0 &&
                  fmi.exit_init(c) == 0 && fmi.do_step(c, 0.0, STEP, 1) == 0,
              "the probe build initialises and steps");
        check(fmi.set_debug_logging(c, 1, 1, &category) == 3,
              "a panic inside the library returns fmi2Error");
        check(fmi.do_step(c, STEP, STEP, 1) == 3, "the instance is in the Error state after it");
        check(fmi.reset(c) == 0, "fmi2Reset brings it back");
        check(run(c, NULL, NULL, 0, 0, trace), "and it runs 10 s again");
        fmi.free_instance(c);
        check(1, "the process goes on after the panic");
        printf("%s\n", failures == 0 ? "all checks passed" : "some checks failed");
        return failures == 0 ? 0 : 1;
    }

    /* Calls out of order are refused. */
    check(fmi.do_step(c, 0.0, STEP, 1) == 3, "fmi2DoStep before initialisation is refused");
    check(fmi.exit_init(c) == 3, "fmi2ExitInitializationMode before entering it is refused");

    {
        fmi2Component probe = instantiate(guid);
        fmi2ValueReference m2 = M2;
        double value = 60.0;
        fmi.setup(probe, 0, 0.0, 0.0, 1, 1.0);
        fmi.enter_init(probe);
        fmi.exit_init(probe);
        check(fmi.set_real(probe, &m2, 1, &value) == 3,
              "a fixed parameter is refused after initialisation");
        fmi.free_instance(probe);
    }

    /* Table II (the defaults) for 10 s. */
    static double table_two[STEPS + 1], optimum[STEPS + 1], again[STEPS + 1], half_car[STEPS + 1],
        full_vehicle[STEPS + 1];
    check(run(c, NULL, NULL, 0, 0, table_two), "Table II runs 10 s");

    /* FMU state: taken at 10 s, stepped on, restored, and through serialisation. */
    {
        fmi2ValueReference seat = SEAT_ACCELERATION;
        fmi2FMUstate state = NULL, restored = NULL;
        double first[100], second[100], third[100];
        int stepped = 1;
        check(fmi.get_state(c, &state) == 0, "fmi2GetFMUstate");
        for (int i = 0; i < 100; i++) {
            stepped &= fmi.do_step(c, (STEPS + i) * STEP, STEP, 1) == 0;
            stepped &= fmi.get_real(c, &seat, 1, &first[i]) == 0;
        }
        check(fmi.set_state(c, state) == 0, "fmi2SetFMUstate");
        for (int i = 0; i < 100; i++) {
            stepped &= fmi.do_step(c, (STEPS + i) * STEP, STEP, 1) == 0;
            stepped &= fmi.get_real(c, &seat, 1, &second[i]) == 0;
        }
        check(memcmp(first, second, sizeof first) == 0, "a restored state steps on bit for bit");
        size_t size = 0;
        check(fmi.serialized_size(c, state, &size) == 0 && size > 0, "fmi2SerializedFMUstateSize");
        fmi2Byte *bytes = malloc(size);
        check(fmi.serialize(c, state, bytes, size) == 0, "fmi2SerializeFMUstate");
        check(fmi.deserialize(c, bytes, size, &restored) == 0, "fmi2DeSerializeFMUstate");
        {
            /* On an instance of its own: a refused value puts an instance in the Error state. */
            fmi2Component probe = instantiate(guid);
            fmi2FMUstate bad = NULL;
            check(fmi.deserialize(probe, bytes, size / 2, &bad) == 3 && bad == NULL,
                  "a truncated serialized state is refused");
            fmi.free_instance(probe);
        }
        check(fmi.set_state(c, restored) == 0, "a deserialized state is set");
        for (int i = 0; i < 100; i++) {
            stepped &= fmi.do_step(c, (STEPS + i) * STEP, STEP, 1) == 0;
            stepped &= fmi.get_real(c, &seat, 1, &third[i]) == 0;
        }
        check(memcmp(first, third, sizeof first) == 0, "a deserialized state steps on bit for bit");
        check(stepped, "every step after a restored state succeeds");
        free(bytes);
        fmi.free_state(c, &state);
        fmi.free_state(c, &restored);
    }

    /* Reset, then the paper's optimum. */
    check(fmi.terminate(c) == 0, "fmi2Terminate");
    check(fmi.reset(c) == 0, "fmi2Reset");
    {
        const fmi2ValueReference refs[4] = {M2, K2, C2, V};
        const double values[4] = {40.05, 18726.12, 19940.50, 2.48};
        check(run(c, refs, values, 4, 0, optimum), "the paper's optimum runs 10 s after a reset");
    }
    check(fmi.reset(c) == 0, "fmi2Reset again");
    check(run(c, NULL, NULL, 0, 0, again), "Table II runs again");
    check(memcmp(table_two, again, sizeof again) == 0, "after a reset the run is the same, bit for bit");
    check(fmi.reset(c) == 0, "fmi2Reset for the half-car");
    check(run(c, NULL, NULL, 0, 2, half_car), "the half-car on a class C road runs 10 s");
    check(fmi.reset(c) == 0, "fmi2Reset for the full vehicle");
    check(run(c, NULL, NULL, 0, 3, full_vehicle),
          "the full vehicle on two tracks of a class C road runs 10 s");
    check(fmi.terminate(c) == 0, "fmi2Terminate");
    fmi.free_instance(c);

    print_trace("table_two", table_two);
    print_trace("optimum", optimum);
    print_trace("half_car", half_car);
    print_trace("full_vehicle", full_vehicle);
    printf("%s\n", failures == 0 ? "all checks passed" : "some checks failed");
    return failures == 0 ? 0 : 1;
}
