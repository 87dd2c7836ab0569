/* The importer's fmi2CallbackLogger. The logger is variadic (message is a printf format), which
 * stable Rust cannot define, so this shim formats the message and forwards plain strings to a
 * Rust sink. componentEnvironment points to a clpv_log_env provided by the importer. */
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>

typedef void (*clpv_sink_fn)(void *user, const char *instance, int status, const char *category,
                             const char *message);

typedef struct {
    clpv_sink_fn sink;
    void *user;
} clpv_log_env;

void clpv_importer_logger(void *env, const char *instance, int status, const char *category,
                          const char *format, ...) {
    clpv_log_env *e = (clpv_log_env *)env;
    if (e == NULL || e->sink == NULL) return;
    if (format == NULL) {
        e->sink(e->user, instance, status, category, "");
        return;
    }
    char stack[1024];
    va_list ap;
    va_start(ap, format);
    int n = vsnprintf(stack, sizeof stack, format, ap);
    va_end(ap);
    if (n < 0) {
        e->sink(e->user, instance, status, category, format);
        return;
    }
    if ((size_t)n < sizeof stack) {
        e->sink(e->user, instance, status, category, stack);
        return;
    }
    char *heap = (char *)malloc((size_t)n + 1);
    if (heap == NULL) {
        e->sink(e->user, instance, status, category, stack);
        return;
    }
    va_start(ap, format);
    vsnprintf(heap, (size_t)n + 1, format, ap);
    va_end(ap);
    e->sink(e->user, instance, status, category, heap);
    free(heap);
}
