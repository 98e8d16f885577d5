/* The importer's fmi2CallbackLogger. The standard's logger is a C-variadic function
 * (printf-style format and arguments); stable Rust cannot define one, and a Rust function of
 * five arguments called through the variadic type is undefined behaviour. So it is written
 * here, in C, where it formats the message with its arguments and writes one line to stderr. */
#include <stdarg.h>
#include <stdio.h>

static const char *status_name(int status) {
    static const char *names[] = {"OK", "Warning", "Discard", "Error", "Fatal", "Pending"};
    return status >= 0 && status < 6 ? names[status] : "?";
}

void timbertruck_sim_logger(void *env, const char *instance, int status, const char *category, const char *message, ...) {
    char text[4096];
    va_list args;
    (void)env;
    va_start(args, message);
    vsnprintf(text, sizeof text, message ? message : "", args);
    va_end(args);
    fprintf(stderr, "[%s] %s %s: %s\n", instance ? instance : "", status_name(status), category ? category : "", text);
}
