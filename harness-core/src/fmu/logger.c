/*
 * The FMI 2.0 logger callback the harness hands to every FMU it instantiates.
 *
 * The callback is variadic (the message is a printf format with its arguments), which Rust
 * cannot define, so it is written here. It formats the message once, then passes the text to
 * the sink of the instance's environment (a Rust function), which records and shows it.
 *
 * An FMU may be careless or hostile, so this never trusts more than it must:
 *   - NULL instance name, category or message are passed on as NULL (the sink names them);
 *   - any status value is passed on as it is (the sink maps unknown ones);
 *   - the format is interpreted one conversion at a time: %n is never honoured (it would
 *     write through a pointer of the FMU's choosing), a conversion this code does not know
 *     ends the formatting (its argument's type is unknown), and on Linux the string of a
 *     %s is copied only from memory that is readable (a missing argument is garbage, often
 *     not a pointer at all) and at most MAX_ARGUMENT bytes of it;
 *   - the text is cut at MAX_MESSAGE bytes.
 * A missing argument of a numeric conversion still prints whatever the register or stack
 * slot holds: C gives a callee no way to count its arguments.
 */
#define _GNU_SOURCE
#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>
#include <string.h>

#if defined(__linux__)
#include <sys/uio.h>
#include <unistd.h>
#endif

#define MAX_MESSAGE 4096
#define MAX_ARGUMENT 1024

typedef void (*harness_sink)(void *context, const char *instance_name, int status,
                             const char *category, const char *text);

/* What the harness passes to fmi2Instantiate as componentEnvironment. */
typedef struct {
    harness_sink sink;
    void *context;
} harness_environment;

typedef struct {
    char text[MAX_MESSAGE];
    size_t length;
} buffer;

static void append(buffer *out, const char *text, size_t length) {
    size_t room = sizeof out->text - 1 - out->length;
    if (length > room) length = room;
    memcpy(out->text + out->length, text, length);
    out->length += length;
    out->text[out->length] = '\0';
}

/* Copies the NUL-terminated string at `pointer` into `copy` (at most `size - 1` bytes) if
 * that memory can be read; returns 0 if it cannot. */
static int copy_string(const char *pointer, char *copy, size_t size) {
    if (pointer == NULL) return 0;
#if defined(__linux__)
    size_t done = 0;
    while (done < size - 1) {
        /* Read up to the end of the page, so a string ending before an unmapped page is
         * still copied whole. */
        size_t page = 4096;
        size_t to_page_end = page - ((size_t)(pointer + done) % page);
        size_t chunk = size - 1 - done < to_page_end ? size - 1 - done : to_page_end;
        struct iovec local = {copy + done, chunk};
        struct iovec remote = {(void *)(pointer + done), chunk};
        ssize_t got = process_vm_readv(getpid(), &local, 1, &remote, 1, 0);
        if (got <= 0) {
            if (done == 0) return 0;
            break;
        }
        const char *end = memchr(copy + done, '\0', (size_t)got);
        if (end) return 1;
        done += (size_t)got;
    }
    copy[done] = '\0';
    return 1;
#else
    strncpy(copy, pointer, size - 1);
    copy[size - 1] = '\0';
    return 1;
#endif
}

/* Formats `format` with `arguments` into `out`, one conversion at a time. */
static void format_message(buffer *out, const char *format, va_list arguments) {
    const char *p = format;
    while (*p) {
        const char *percent = strchr(p, '%');
        if (!percent) {
            append(out, p, strlen(p));
            return;
        }
        append(out, p, (size_t)(percent - p));
        /* The conversion specification: flags, width, precision, length, conversion. */
        const char *q = percent + 1;
        char spec[64];
        while (*q && strchr("-+ #0'", *q)) q++;
        int star_width = 0, star_precision = 0;
        if (*q == '*') { star_width = 1; q++; } else while (*q >= '0' && *q <= '9') q++;
        if (*q == '.') {
            q++;
            if (*q == '*') { star_precision = 1; q++; } else while (*q >= '0' && *q <= '9') q++;
        }
        int longs = 0, shorts = 0, size_t_length = 0, long_double = 0;
        for (;;) {
            if (*q == 'l') longs++;
            else if (*q == 'h') shorts++;
            else if (*q == 'z' || *q == 't' || *q == 'j') size_t_length = 1;
            else if (*q == 'L') long_double = 1;
            else break;
            q++;
        }
        char conversion = *q;
        if (conversion == '\0') {
            append(out, percent, strlen(percent));
            return;
        }
        size_t spec_length = (size_t)(q - percent) + 1;
        if (spec_length >= sizeof spec) {
            append(out, percent, strlen(percent));
            return;
        }
        memcpy(spec, percent, spec_length);
        spec[spec_length] = '\0';
        int width = star_width ? va_arg(arguments, int) : 0;
        int precision = star_precision ? va_arg(arguments, int) : 0;
        char piece[MAX_ARGUMENT + 64];
        int written = -1;
#define FORMAT(value)                                                                       \
    (star_width && star_precision ? snprintf(piece, sizeof piece, spec, width, precision, value) \
     : star_width                 ? snprintf(piece, sizeof piece, spec, width, value)            \
     : star_precision             ? snprintf(piece, sizeof piece, spec, precision, value)        \
                                  : snprintf(piece, sizeof piece, spec, value))
        switch (conversion) {
        case '%':
            written = snprintf(piece, sizeof piece, "%%");
            break;
        case 'd': case 'i': case 'o': case 'u': case 'x': case 'X': case 'c':
            if (size_t_length) written = FORMAT(va_arg(arguments, size_t));
            else if (longs >= 2) written = FORMAT(va_arg(arguments, long long));
            else if (longs == 1) written = FORMAT(va_arg(arguments, long));
            else written = FORMAT(va_arg(arguments, int));
            (void)shorts;
            break;
        case 'e': case 'E': case 'f': case 'F': case 'g': case 'G': case 'a': case 'A':
            if (long_double) written = FORMAT(va_arg(arguments, long double));
            else written = FORMAT(va_arg(arguments, double));
            break;
        case 'p':
            written = FORMAT(va_arg(arguments, void *));
            break;
        case 's': {
            if (longs) {
                /* A wide string: not formatted (see the default case). */
                append(out, percent, strlen(percent));
                return;
            }
            const char *string = va_arg(arguments, const char *);
            char copy[MAX_ARGUMENT + 1];
            if (string == NULL) {
                written = snprintf(piece, sizeof piece, "(null)");
            } else if (!copy_string(string, copy, sizeof copy)) {
                written = snprintf(piece, sizeof piece, "(unreadable string)");
            } else {
                /* Keep width and precision, formatting the copy. */
                written = FORMAT((const char *)copy);
            }
            break;
        }
        case 'n':
            (void)va_arg(arguments, void *);
            written = 0;
            piece[0] = '\0';
            break;
        default:
            /* Unknown conversion: its argument's type is unknown, so stop here. */
            append(out, percent, strlen(percent));
            return;
        }
#undef FORMAT
        if (written > 0) {
            size_t length = (size_t)written < sizeof piece ? (size_t)written : sizeof piece - 1;
            append(out, piece, length);
        }
        p = q + 1;
    }
}

void harness_fmi2_logger(void *environment, const char *instance_name, int status,
                         const char *category, const char *message, ...) {
    harness_environment *target = environment;
    if (target == NULL || target->sink == NULL) return;
    buffer out;
    out.length = 0;
    out.text[0] = '\0';
    if (message != NULL) {
        va_list arguments;
        va_start(arguments, message);
        format_message(&out, message, arguments);
        va_end(arguments);
    }
    target->sink(target->context, instance_name, status, category,
                 message != NULL ? out.text : NULL);
}
