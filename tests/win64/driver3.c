/* The lifecycle checks of driver.c through FMI 3.0's functions, on the same library (it
 * exports both versions): built with gcc it loads the linux64 library, built with MinGW-w64
 * (and run under wine) the win64 DLL. It prints one line per check ("ok ..." or "FAIL ...")
 * and the traces of the seat acceleration as the bits of each double in hex, under the same
 * names as driver.c, so that both platforms' and both versions' traces can be compared bit
 * for bit.
 *
 *   driver3 LIBRARY INSTANTIATION_TOKEN
 *
 * Exit status: 0 when every check passed, 1 otherwise. */
#include <stdbool.h>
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

/* The FMI 3.0 types and the functions used, as fmi3FunctionTypes.h declares them. */
typedef void *fmi3Instance;
typedef void *fmi3FMUState;
typedef uint32_t fmi3ValueReference;
typedef int fmi3Status; /* fmi3OK 0, fmi3Warning 1, fmi3Discard 2, fmi3Error 3, fmi3Fatal 4 */
typedef void (*LogMessage)(void *, fmi3Status, const char *, const char *);
typedef fmi3Instance (*Instantiate)(const char *, const char *, const char *, bool, bool, bool,
                                    bool, const fmi3ValueReference *, size_t, void *,
                                    LogMessage, void *);
typedef void (*FreeInstance)(fmi3Instance);
typedef fmi3Status (*EnterInitialization)(fmi3Instance, bool, double, double, bool, double);
typedef fmi3Status (*Simple)(fmi3Instance);
typedef fmi3Status (*SetFloat64)(fmi3Instance, const fmi3ValueReference *, size_t,
                                 const double *, size_t);
typedef fmi3Status (*GetFloat64)(fmi3Instance, const fmi3ValueReference *, size_t, double *,
                                 size_t);
typedef fmi3Status (*SetInt64)(fmi3Instance, const fmi3ValueReference *, size_t,
                               const int64_t *, size_t);
typedef fmi3Status (*DoStep)(fmi3Instance, double, double, bool, bool *, bool *, bool *,
                             double *);
typedef fmi3Status (*GetState)(fmi3Instance, fmi3FMUState *);
typedef fmi3Status (*SetState)(fmi3Instance, fmi3FMUState);
typedef fmi3Status (*FreeState)(fmi3Instance, fmi3FMUState *);
typedef fmi3Status (*SerializedSize)(fmi3Instance, fmi3FMUState, size_t *);
typedef fmi3Status (*Serialize)(fmi3Instance, fmi3FMUState, uint8_t *, size_t);
typedef fmi3Status (*Deserialize)(fmi3Instance, const uint8_t *, size_t, fmi3FMUState *);

static struct {
    Instantiate instantiate;
    FreeInstance free_instance;
    EnterInitialization enter_init;
    Simple exit_init, terminate, reset;
    SetFloat64 set_float64;
    GetFloat64 get_float64;
    SetInt64 set_int64;
    DoStep do_step;
    GetState get_state;
    SetState set_state;
    FreeState free_state;
    SerializedSize serialized_size;
    Serialize serialize;
    Deserialize deserialize;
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

static void logger(void *environment, fmi3Status status, const char *category,
                   const char *message) {
    (void)environment;
    (void)status;
    (void)category;
    (void)message; /* the FMU's messages are not part of the comparison */
}

static uint64_t bits(double value) {
    uint64_t word;
    memcpy(&word, &value, sizeof word);
    return word;
}

static fmi3Instance instantiate(const char *token) {
    return fmi.instantiate("driver", token, NULL, false, false, false, false, NULL, 0, NULL,
                           logger, NULL);
}

static fmi3Status step(fmi3Instance c, double time) {
    bool event = true, terminate = true, early = true;
    double reached = -1.0;
    fmi3Status status = fmi.do_step(c, time, STEP, true, &event, &terminate, &early, &reached);
    if (status == 0 && (event || terminate || early || reached != time + STEP)) return 3;
    return status;
}

static int run(fmi3Instance c, const fmi3ValueReference *refs, const double *values, size_t n,
               int model, double *trace) {
    fmi3ValueReference seat = model == 3 ? SEAT_ACCELERATION_Y : SEAT_ACCELERATION;
    if (n > 0 && fmi.set_float64(c, refs, n, values, n) != 0) return 0;
    if (model != 0) {
        fmi3ValueReference which[2] = {MODEL, ROAD_CLASS};
        int64_t chosen[2] = {model, 3 /* class C */};
        if (fmi.set_int64(c, which, 2, chosen, 2) != 0) return 0;
    }
    if (fmi.enter_init(c, false, 0.0, 0.0, false, 0.0) != 0 || fmi.exit_init(c) != 0) return 0;
    if (fmi.get_float64(c, &seat, 1, &trace[0], 1) != 0) return 0;
    for (int i = 0; i < STEPS; i++) {
        if (step(c, i * STEP) != 0) return 0;
        if (fmi.get_float64(c, &seat, 1, &trace[i + 1], 1) != 0) return 0;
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
        fprintf(stderr, "usage: driver3 LIBRARY INSTANTIATION_TOKEN\n");
        return 2;
    }
    const char *token = argv[2];
    Library library = open_library(argv[1]);
    if (library == NULL) {
        printf("FAIL cannot load %s\n", argv[1]);
        return 1;
    }
    LOAD(instantiate, "fmi3InstantiateCoSimulation");
    LOAD(free_instance, "fmi3FreeInstance");
    LOAD(enter_init, "fmi3EnterInitializationMode");
    LOAD(exit_init, "fmi3ExitInitializationMode");
    LOAD(terminate, "fmi3Terminate");
    LOAD(reset, "fmi3Reset");
    LOAD(set_float64, "fmi3SetFloat64");
    LOAD(get_float64, "fmi3GetFloat64");
    LOAD(set_int64, "fmi3SetInt64");
    LOAD(do_step, "fmi3DoStep");
    LOAD(get_state, "fmi3GetFMUState");
    LOAD(set_state, "fmi3SetFMUState");
    LOAD(free_state, "fmi3FreeFMUState");
    LOAD(serialized_size, "fmi3SerializedFMUStateSize");
    LOAD(serialize, "fmi3SerializeFMUState");
    LOAD(deserialize, "fmi3DeserializeFMUState");

    check(instantiate("{00000000-0000-0000-0000-000000000000}") == NULL,
          "an instance with a wrong instantiation token is refused");
    check(fmi.instantiate("driver", token, NULL, false, false, true, false, NULL, 0, NULL,
                          logger, NULL) == NULL,
          "event mode is refused (the FMU has none)");
    fmi3Instance c = instantiate(token);
    check(c != NULL, "instantiate with the instantiation token");
    if (c == NULL) return 1;

    /* Calls out of order are refused. */
    check(step(c, 0.0) == 3, "fmi3DoStep before initialisation is refused");
    check(fmi.exit_init(c) == 3, "fmi3ExitInitializationMode before entering it is refused");
    {
        fmi3Instance probe = instantiate(token);
        fmi3ValueReference m2 = M2;
        double value = 60.0;
        fmi.enter_init(probe, false, 0.0, 0.0, true, 1.0);
        fmi.exit_init(probe);
        check(fmi.set_float64(probe, &m2, 1, &value, 1) == 3,
              "a fixed parameter is refused after initialisation");
        fmi.free_instance(probe);
    }
    {
        fmi3Instance probe = instantiate(token);
        fmi3ValueReference m2 = M2;
        double values[2] = {60.0, 61.0};
        check(fmi.set_float64(probe, &m2, 1, values, 2) == 3,
              "a call whose nValues does not match its scalars is refused");
        fmi.free_instance(probe);
    }

    static double table_two[STEPS + 1], optimum[STEPS + 1], again[STEPS + 1], half_car[STEPS + 1],
        full_vehicle[STEPS + 1];
    check(run(c, NULL, NULL, 0, 0, table_two), "Table II runs 10 s");

    /* FMU state: taken at 10 s, stepped on, restored, and through serialisation. */
    {
        fmi3ValueReference seat = SEAT_ACCELERATION;
        fmi3FMUState state = NULL, restored = NULL;
        double first[100], second[100], third[100];
        int stepped = 1;
        check(fmi.get_state(c, &state) == 0, "fmi3GetFMUState");
        for (int i = 0; i < 100; i++) {
            stepped &= step(c, (STEPS + i) * STEP) == 0;
            stepped &= fmi.get_float64(c, &seat, 1, &first[i], 1) == 0;
        }
        check(fmi.set_state(c, state) == 0, "fmi3SetFMUState");
        for (int i = 0; i < 100; i++) {
            stepped &= step(c, (STEPS + i) * STEP) == 0;
            stepped &= fmi.get_float64(c, &seat, 1, &second[i], 1) == 0;
        }
        check(memcmp(first, second, sizeof first) == 0, "a restored state steps on bit for bit");
        size_t size = 0;
        check(fmi.serialized_size(c, state, &size) == 0 && size > 0, "fmi3SerializedFMUStateSize");
        uint8_t *bytes = malloc(size);
        check(fmi.serialize(c, state, bytes, size) == 0, "fmi3SerializeFMUState");
        check(fmi.deserialize(c, bytes, size, &restored) == 0, "fmi3DeserializeFMUState");
        {
            fmi3Instance probe = instantiate(token);
            fmi3FMUState bad = NULL;
            check(fmi.deserialize(probe, bytes, size / 2, &bad) == 3 && bad == NULL,
                  "a truncated serialized state is refused");
            fmi.free_instance(probe);
        }
        check(fmi.set_state(c, restored) == 0, "a deserialized state is set");
        for (int i = 0; i < 100; i++) {
            stepped &= step(c, (STEPS + i) * STEP) == 0;
            stepped &= fmi.get_float64(c, &seat, 1, &third[i], 1) == 0;
        }
        check(memcmp(first, third, sizeof first) == 0, "a deserialized state steps on bit for bit");
        check(stepped, "every step after a restored state succeeds");
        free(bytes);
        fmi.free_state(c, &state);
        fmi.free_state(c, &restored);
    }

    check(fmi.terminate(c) == 0, "fmi3Terminate");
    check(fmi.reset(c) == 0, "fmi3Reset");
    {
        const fmi3ValueReference refs[4] = {M2, K2, C2, V};
        const double values[4] = {40.05, 18726.12, 19940.50, 2.48};
        check(run(c, refs, values, 4, 0, optimum), "the paper's optimum runs 10 s after a reset");
    }
    check(fmi.reset(c) == 0, "fmi3Reset again");
    check(run(c, NULL, NULL, 0, 0, again), "Table II runs again");
    check(memcmp(table_two, again, sizeof again) == 0, "after a reset the run is the same, bit for bit");
    check(fmi.reset(c) == 0, "fmi3Reset for the half-car");
    check(run(c, NULL, NULL, 0, 2, half_car), "the half-car on a class C road runs 10 s");
    check(fmi.reset(c) == 0, "fmi3Reset for the full vehicle");
    check(run(c, NULL, NULL, 0, 3, full_vehicle),
          "the full vehicle on two tracks of a class C road runs 10 s");
    check(fmi.terminate(c) == 0, "fmi3Terminate");
    fmi.free_instance(c);

    print_trace("table_two", table_two);
    print_trace("optimum", optimum);
    print_trace("half_car", half_car);
    print_trace("full_vehicle", full_vehicle);
    printf("%s\n", failures == 0 ? "all checks passed" : "some checks failed");
    return failures == 0 ? 0 : 1;
}
