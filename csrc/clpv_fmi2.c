/* cluster-lpv C runtime: the FMI 2.0 co-simulation functions over one state machine, the same
 * states, checks and messages as the Rust runtime (src/fmi/instance.rs, capi.rs, abi.rs,
 * state.rs). The state-mask table, the variable table, value references, start values, state
 * names and log categories come from the generated clpv_model.c. */
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fmi2Functions.h"
#include "clpv.h"

#define CLPV_MAGIC 0x434c5056u       /* "CLPV" */
#define CLPV_STATE_MAGIC 0x53545654u /* saved FMU state */
#define CLPV_MAX_ARRAY ((size_t)1 << 20)
#define CLPV_MSG 2048
/* relative tolerance on currentCommunicationPoint (src/fmi/instance.rs TIME_RTOL) */
#define CLPV_TIME_RTOL 1e-9

typedef struct clpv_saved {
    uint32_t magic;
    struct clpv_saved *next;
    int state;
    double time, start_time, stop_time;
    int has_stop, outputs_dirty;
    clpv_values values;
    clpv_model *model;
} clpv_saved;

struct clpv_ctx {
    uint32_t magic;
    char *name;
    fmi2CallbackLogger logger;
    fmi2ComponentEnvironment env;
    fmi2CallbackAllocateMemory allocate;
    fmi2CallbackFreeMemory free_memory;
    int logging_on;
    unsigned char enabled[CLPV_N_LOG_CATEGORIES];
    int state;
    double time, start_time, stop_time;
    int has_stop, outputs_dirty;
    int last_step_status;
    clpv_values values;
    clpv_model *model;
    clpv_saved *saved;
    char msg[CLPV_MSG];
    char err[CLPV_MSG / 2];
};

/* ------------------------------------------------------------------------------------------
 * memory and text */

void *clpv_alloc(clpv_ctx *ctx, size_t n, size_t size) {
    void *p;
    if (n == 0 || size == 0) n = size = 1;
    if (ctx != NULL && ctx->allocate != NULL) {
        p = ctx->allocate(n, size);
        if (p != NULL) memset(p, 0, n * size);
        return p;
    }
    return calloc(n, size);
}

void clpv_release(clpv_ctx *ctx, void *p) {
    if (p == NULL) return;
    if (ctx != NULL && ctx->free_memory != NULL) ctx->free_memory(p);
    else free(p);
}

const char *clpv_fmt(char *buf, double x) {
    int p;
    if (x != x) {
        strcpy(buf, "NaN");
        return buf;
    }
    if (x == HUGE_VAL || x == -HUGE_VAL) {
        strcpy(buf, x > 0 ? "inf" : "-inf");
        return buf;
    }
    for (p = 1; p <= 17; p++) {
        snprintf(buf, CLPV_NUM, "%.*g", p, x);
        if (strtod(buf, NULL) == x) break;
    }
    return buf;
}

static int category_index(const char *name) {
    int i;
    for (i = 0; i < CLPV_N_LOG_CATEGORIES; i++)
        if (strcmp(clpv_log_categories[i], name) == 0) return i;
    return -1;
}

static int log_enabled(const clpv_ctx *ctx, const char *category) {
    int all = category_index("logAll"), k = category_index(category);
    return ctx->logging_on && ((all >= 0 && ctx->enabled[all]) || (k >= 0 && ctx->enabled[k]));
}

/* Warnings, errors and fatal errors are always reported; the rest when enabled. The message is
 * the argument of "%s", never the format. */
static void clpv_log(clpv_ctx *ctx, int status, const char *category, const char *msg) {
    int always = status == CLPV_WARNING || status == CLPV_ERROR || status == CLPV_FATAL;
    if (ctx->logger == NULL || !(always || log_enabled(ctx, category))) return;
    ctx->logger(ctx->env, ctx->name, (fmi2Status)status, category, "%s", msg);
}

void clpv_warn(clpv_ctx *ctx, const char *msg) { clpv_log(ctx, CLPV_WARNING, "logStatusWarning", msg); }

static void vformat(clpv_ctx *ctx, const char *fmt, va_list ap) {
    vsnprintf(ctx->msg, sizeof ctx->msg, fmt, ap);
}

/* logs an error and enters the Error state */
static fmi2Status fail(clpv_ctx *ctx, const char *fmt, ...) {
    va_list ap;
    va_start(ap, fmt);
    vformat(ctx, fmt, ap);
    va_end(ap);
    clpv_log(ctx, CLPV_ERROR, "logStatusError", ctx->msg);
    ctx->state = CLPV_ST_ERROR;
    return fmi2Error;
}

static void log_call(clpv_ctx *ctx, const char *fmt, ...) {
    va_list ap;
    if (!log_enabled(ctx, "logCalls")) return;
    va_start(ap, fmt);
    vformat(ctx, fmt, ap);
    va_end(ap);
    clpv_log(ctx, CLPV_OK, "logCalls", ctx->msg);
}

/* ------------------------------------------------------------------------------------------
 * the state machine */

static clpv_ctx *instance(fmi2Component c) {
    clpv_ctx *ctx = (clpv_ctx *)c;
    if (ctx == NULL || ctx->magic != CLPV_MAGIC) return NULL;
    return ctx;
}

/* 0 when the call is allowed now, else the status returned (and logged) */
static int check_state(clpv_ctx *ctx, int call, const char *fn) {
    if (ctx->state == CLPV_ST_FATAL) {
        snprintf(ctx->msg, sizeof ctx->msg,
                 "%s: the instance is in state Fatal after an earlier fatal error; only "
                 "fmi2FreeInstance is possible",
                 fn);
        clpv_log(ctx, CLPV_FATAL, "logStatusFatal", ctx->msg);
        return fmi2Fatal;
    }
    if ((clpv_masks[call] & (1u << ctx->state)) == 0) {
        return fail(ctx, "%s is not allowed in state %s (FMI 2.0 co-simulation state machine)", fn,
                    clpv_state_names[ctx->state]);
    }
    return 0;
}

static int count_arg(clpv_ctx *ctx, const char *fn, const char *what, const void *p, size_t n) {
    if (n == 0) return 0;
    if (n > CLPV_MAX_ARRAY)
        return fail(ctx, "%s: %s count %lu is not plausible (limit %lu)", fn, what,
                    (unsigned long)n, (unsigned long)CLPV_MAX_ARRAY);
    if (p == NULL) return fail(ctx, "%s: %s is NULL but its count is %lu", fn, what, (unsigned long)n);
    return 0;
}

static const char *const TYPE_NAMES[4] = {"Real", "Integer", "Boolean", "String"};

static unsigned type_count(int type) {
    switch (type) {
    case CLPV_REAL: return CLPV_N_REAL;
    case CLPV_INTEGER: return CLPV_N_INTEGER;
    case CLPV_BOOLEAN: return CLPV_N_BOOLEAN;
    default: return CLPV_N_STRING;
    }
}

static const clpv_var *var_of(int type, unsigned vr) {
    switch (type) {
    case CLPV_REAL: return &clpv_vars[clpv_real_var[vr]];
    case CLPV_INTEGER: return &clpv_vars[clpv_integer_var[vr]];
    default: return &clpv_vars[clpv_boolean_var[vr]];
    }
}

static int check_vrs(clpv_ctx *ctx, const char *fn, int type, const fmi2ValueReference *vr,
                     size_t n) {
    unsigned count = type_count(type);
    size_t i;
    for (i = 0; i < n; i++) {
        if (vr[i] >= count)
            return fail(ctx, "%s: value reference %u is not a %s variable of this model (valid: 0..%u)",
                        fn, vr[i], TYPE_NAMES[type], count == 0 ? 0u : count - 1);
    }
    return 0;
}

static int prepare_get(clpv_ctx *ctx, const char *fn, int type, const fmi2ValueReference *vr,
                       size_t n, const void *value) {
    int s;
    if ((s = count_arg(ctx, fn, "vr", vr, n)) != 0) return s;
    if ((s = count_arg(ctx, fn, "value", value, n)) != 0) return s;
    if ((s = check_state(ctx, CLPV_CALL_GET, fn)) != 0) return s;
    if ((s = check_vrs(ctx, fn, type, vr, n)) != 0) return s;
    if ((ctx->state == CLPV_ST_INITIALIZATIONMODE || ctx->state == CLPV_ST_STEPCOMPLETE) &&
        ctx->outputs_dirty) {
        if (ctx->state == CLPV_ST_INITIALIZATIONMODE &&
            clpv_model_initialize(ctx, ctx->model, &ctx->values, ctx->err, sizeof ctx->err) != CLPV_OK)
            return fail(ctx, "fmi2Get*: cannot evaluate the model during initialisation: %s", ctx->err);
        if (ctx->state == CLPV_ST_STEPCOMPLETE &&
            clpv_model_update_outputs(ctx, ctx->model, &ctx->values, ctx->err, sizeof ctx->err) != CLPV_OK)
            return fail(ctx, "fmi2Get*: %s", ctx->err);
        ctx->outputs_dirty = 0;
    }
    return 0;
}

static int prepare_set(clpv_ctx *ctx, const char *fn, int type, const fmi2ValueReference *vr,
                       size_t n, const void *value) {
    int s;
    unsigned phase;
    size_t i;
    if ((s = count_arg(ctx, fn, "vr", vr, n)) != 0) return s;
    if ((s = count_arg(ctx, fn, "value", value, n)) != 0) return s;
    if ((s = check_state(ctx, CLPV_CALL_SET, fn)) != 0) return s;
    if ((s = check_vrs(ctx, fn, type, vr, n)) != 0) return s;
    phase = ctx->state == CLPV_ST_INSTANTIATED          ? CLPV_SET_INSTANTIATED
            : ctx->state == CLPV_ST_INITIALIZATIONMODE ? CLPV_SET_INITIALIZATION
                                                        : CLPV_SET_STEP;
    for (i = 0; i < n; i++) {
        const clpv_var *v = var_of(type, vr[i]);
        if ((v->settable & phase) == 0)
            return fail(ctx, "%s: variable '%s' (causality %s, variability %s) cannot be set in state %s",
                        fn, v->name, v->causality, v->variability, clpv_state_names[ctx->state]);
    }
    return 0;
}

/* ------------------------------------------------------------------------------------------
 * FMI 2.0 functions */

const char *fmi2GetTypesPlatform(void) { return fmi2TypesPlatform; }
const char *fmi2GetVersion(void) { return fmi2Version; }

fmi2Status fmi2SetDebugLogging(fmi2Component c, fmi2Boolean loggingOn, size_t nCategories,
                               const fmi2String categories[]) {
    clpv_ctx *ctx = instance(c);
    size_t i;
    int s, k;
    if (ctx == NULL) return fmi2Error;
    if ((s = check_state(ctx, CLPV_CALL_SETDEBUGLOGGING, "fmi2SetDebugLogging")) != 0) return (fmi2Status)s;
    if ((s = count_arg(ctx, "fmi2SetDebugLogging", "categories", categories, nCategories)) != 0)
        return (fmi2Status)s;
    for (i = 0; i < nCategories; i++) {
        if (categories[i] == NULL || category_index(categories[i]) < 0) {
            char known[512] = "";
            for (k = 0; k < CLPV_N_LOG_CATEGORIES; k++) {
                if (k > 0) strncat(known, ", ", sizeof known - strlen(known) - 1);
                strncat(known, clpv_log_categories[k], sizeof known - strlen(known) - 1);
            }
            return fail(ctx, "fmi2SetDebugLogging: unknown log category '%s'; this FMU declares %s",
                        categories[i] == NULL ? "(null)" : categories[i], known);
        }
    }
    if (nCategories == 0) {
        for (k = 0; k < CLPV_N_LOG_CATEGORIES; k++) ctx->enabled[k] = loggingOn != fmi2False;
    } else {
        for (i = 0; i < nCategories; i++)
            ctx->enabled[category_index(categories[i])] = loggingOn != fmi2False;
    }
    ctx->logging_on = 0;
    for (k = 0; k < CLPV_N_LOG_CATEGORIES; k++) ctx->logging_on |= ctx->enabled[k];
    return fmi2OK;
}

fmi2Component fmi2Instantiate(fmi2String instanceName, fmi2Type fmuType, fmi2String fmuGUID,
                              fmi2String fmuResourceLocation,
                              const fmi2CallbackFunctions *functions, fmi2Boolean visible,
                              fmi2Boolean loggingOn) {
    clpv_ctx tmp, *ctx;
    size_t len;
    int k;
    (void)fmuResourceLocation;
    (void)visible;
    if (functions == NULL) return NULL;
    memset(&tmp, 0, sizeof tmp);
    tmp.logger = functions->logger;
    tmp.env = functions->componentEnvironment;
    tmp.allocate = functions->allocateMemory;
    tmp.free_memory = functions->freeMemory;
    tmp.name = (char *)(instanceName != NULL ? instanceName : "");
    tmp.logging_on = loggingOn != fmi2False;
    for (k = 0; k < CLPV_N_LOG_CATEGORIES; k++) tmp.enabled[k] = 1;
    if (instanceName == NULL || instanceName[0] == '\0') {
        clpv_log(&tmp, CLPV_ERROR, "logStatusError", "fmi2Instantiate: instanceName must be a non-empty string");
        return NULL;
    }
    if (fmuType != fmi2CoSimulation) {
        snprintf(tmp.msg, sizeof tmp.msg,
                 "fmi2Instantiate: fmuType %d requested, but this FMU implements only fmi2CoSimulation (%d)",
                 (int)fmuType, (int)fmi2CoSimulation);
        clpv_log(&tmp, CLPV_ERROR, "logStatusError", tmp.msg);
        return NULL;
    }
    if (fmuGUID == NULL) {
        clpv_log(&tmp, CLPV_ERROR, "logStatusError", "fmi2Instantiate: fmuGUID is NULL");
        return NULL;
    }
    if (strcmp(fmuGUID, CLPV_GUID) != 0) {
        snprintf(tmp.msg, sizeof tmp.msg,
                 "fmi2Instantiate: fmuGUID %.200s matches no model in this binary (it implements: %s, "
                 "GUID %s); is the FMU's modelDescription.xml from another build?",
                 fmuGUID, CLPV_MODEL_IDENTIFIER, CLPV_GUID);
        clpv_log(&tmp, CLPV_ERROR, "logStatusError", tmp.msg);
        return NULL;
    }
    ctx = (clpv_ctx *)clpv_alloc(&tmp, 1, sizeof *ctx);
    len = strlen(instanceName);
    if (ctx == NULL) {
        clpv_log(&tmp, CLPV_ERROR, "logStatusError", "fmi2Instantiate: out of memory");
        return NULL;
    }
    *ctx = tmp;
    ctx->name = (char *)clpv_alloc(&tmp, len + 1, 1);
    ctx->model = (clpv_model *)clpv_alloc(&tmp, 1, clpv_model_size);
    if (ctx->name == NULL || ctx->model == NULL) {
        clpv_release(&tmp, ctx->name);
        clpv_release(&tmp, ctx->model);
        clpv_release(&tmp, ctx);
        clpv_log(&tmp, CLPV_ERROR, "logStatusError", "fmi2Instantiate: out of memory");
        return NULL;
    }
    memcpy(ctx->name, instanceName, len + 1);
    ctx->magic = CLPV_MAGIC;
    ctx->state = CLPV_ST_INSTANTIATED;
    ctx->outputs_dirty = 1;
    ctx->last_step_status = fmi2OK;
    memcpy(ctx->values.real, clpv_real_start, sizeof ctx->values.real);
    memcpy(ctx->values.integer, clpv_integer_start, sizeof ctx->values.integer);
    memcpy(ctx->values.boolean, clpv_boolean_start, sizeof ctx->values.boolean);
    clpv_model_fresh(ctx->model);
    log_call(ctx, "fmi2Instantiate: instance '%s' of %s created", ctx->name, CLPV_MODEL_IDENTIFIER);
    return ctx;
}

static void free_saved(clpv_ctx *ctx, clpv_saved *s) {
    clpv_model_release(ctx, s->model);
    clpv_release(ctx, s->model);
    s->magic = 0;
    clpv_release(ctx, s);
}

void fmi2FreeInstance(fmi2Component c) {
    clpv_ctx *ctx = instance(c);
    clpv_saved *s, *next;
    if (ctx == NULL) return;
    log_call(ctx, "fmi2FreeInstance()");
    for (s = ctx->saved; s != NULL; s = next) {
        next = s->next;
        free_saved(ctx, s);
    }
    clpv_model_release(ctx, ctx->model);
    clpv_release(ctx, ctx->model);
    clpv_release(ctx, ctx->name);
    ctx->magic = 0;
    clpv_release(ctx, ctx);
}

fmi2Status fmi2SetupExperiment(fmi2Component c, fmi2Boolean toleranceDefined, fmi2Real tolerance,
                               fmi2Real startTime, fmi2Boolean stopTimeDefined, fmi2Real stopTime) {
    clpv_ctx *ctx = instance(c);
    const char *fn = "fmi2SetupExperiment";
    char a[CLPV_NUM], b[CLPV_NUM];
    int s;
    if (ctx == NULL) return fmi2Error;
    if ((s = check_state(ctx, CLPV_CALL_SETUPEXPERIMENT, fn)) != 0) return (fmi2Status)s;
    log_call(ctx, "%s(toleranceDefined=%d, startTime=%s, stopTimeDefined=%d)", fn, toleranceDefined,
             clpv_fmt(a, startTime), stopTimeDefined);
    if (!isfinite(startTime)) return fail(ctx, "%s: startTime = %s is not finite", fn, clpv_fmt(a, startTime));
    if (toleranceDefined && !(isfinite(tolerance) && tolerance > 0.0))
        return fail(ctx, "%s: tolerance = %s must be finite and > 0", fn, clpv_fmt(a, tolerance));
    if (stopTimeDefined && !(isfinite(stopTime) && stopTime >= startTime))
        return fail(ctx, "%s: stopTime = %s must be finite and >= startTime = %s", fn,
                    clpv_fmt(a, stopTime), clpv_fmt(b, startTime));
    ctx->start_time = ctx->time = startTime;
    ctx->has_stop = stopTimeDefined != fmi2False;
    ctx->stop_time = ctx->has_stop ? stopTime : 0.0;
    return fmi2OK;
}

fmi2Status fmi2EnterInitializationMode(fmi2Component c) {
    clpv_ctx *ctx = instance(c);
    int s;
    if (ctx == NULL) return fmi2Error;
    if ((s = check_state(ctx, CLPV_CALL_ENTERINITIALIZATIONMODE, "fmi2EnterInitializationMode")) != 0)
        return (fmi2Status)s;
    log_call(ctx, "fmi2EnterInitializationMode()");
    ctx->state = CLPV_ST_INITIALIZATIONMODE;
    ctx->outputs_dirty = 1;
    return fmi2OK;
}

fmi2Status fmi2ExitInitializationMode(fmi2Component c) {
    clpv_ctx *ctx = instance(c);
    int s;
    if (ctx == NULL) return fmi2Error;
    if ((s = check_state(ctx, CLPV_CALL_EXITINITIALIZATIONMODE, "fmi2ExitInitializationMode")) != 0)
        return (fmi2Status)s;
    log_call(ctx, "fmi2ExitInitializationMode()");
    if (clpv_model_initialize(ctx, ctx->model, &ctx->values, ctx->err, sizeof ctx->err) != CLPV_OK)
        return fail(ctx, "fmi2ExitInitializationMode: %s", ctx->err);
    ctx->state = CLPV_ST_STEPCOMPLETE;
    ctx->outputs_dirty = 0;
    return fmi2OK;
}

fmi2Status fmi2Terminate(fmi2Component c) {
    clpv_ctx *ctx = instance(c);
    int s;
    if (ctx == NULL) return fmi2Error;
    if ((s = check_state(ctx, CLPV_CALL_TERMINATE, "fmi2Terminate")) != 0) return (fmi2Status)s;
    log_call(ctx, "fmi2Terminate()");
    ctx->state = CLPV_ST_TERMINATED;
    return fmi2OK;
}

fmi2Status fmi2Reset(fmi2Component c) {
    clpv_ctx *ctx = instance(c);
    int s;
    if (ctx == NULL) return fmi2Error;
    if ((s = check_state(ctx, CLPV_CALL_RESET, "fmi2Reset")) != 0) return (fmi2Status)s;
    log_call(ctx, "fmi2Reset()");
    clpv_model_release(ctx, ctx->model);
    clpv_model_fresh(ctx->model);
    memcpy(ctx->values.real, clpv_real_start, sizeof ctx->values.real);
    memcpy(ctx->values.integer, clpv_integer_start, sizeof ctx->values.integer);
    memcpy(ctx->values.boolean, clpv_boolean_start, sizeof ctx->values.boolean);
    ctx->state = CLPV_ST_INSTANTIATED;
    ctx->time = ctx->start_time = ctx->stop_time = 0.0;
    ctx->has_stop = 0;
    ctx->outputs_dirty = 1;
    ctx->last_step_status = fmi2OK;
    return fmi2OK;
}

fmi2Status fmi2GetReal(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, fmi2Real value[]) {
    clpv_ctx *ctx = instance(c);
    size_t i;
    int s;
    if (ctx == NULL) return fmi2Error;
    if ((s = prepare_get(ctx, "fmi2GetReal", CLPV_REAL, vr, nvr, value)) != 0) return (fmi2Status)s;
    for (i = 0; i < nvr; i++) value[i] = ctx->values.real[vr[i]];
    return fmi2OK;
}

fmi2Status fmi2GetInteger(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                          fmi2Integer value[]) {
    clpv_ctx *ctx = instance(c);
    size_t i;
    int s;
    if (ctx == NULL) return fmi2Error;
    if ((s = prepare_get(ctx, "fmi2GetInteger", CLPV_INTEGER, vr, nvr, value)) != 0) return (fmi2Status)s;
    for (i = 0; i < nvr; i++) value[i] = ctx->values.integer[vr[i]];
    return fmi2OK;
}

fmi2Status fmi2GetBoolean(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                          fmi2Boolean value[]) {
    clpv_ctx *ctx = instance(c);
    size_t i;
    int s;
    if (ctx == NULL) return fmi2Error;
    if ((s = prepare_get(ctx, "fmi2GetBoolean", CLPV_BOOLEAN, vr, nvr, value)) != 0) return (fmi2Status)s;
    for (i = 0; i < nvr; i++) value[i] = ctx->values.boolean[vr[i]];
    return fmi2OK;
}

fmi2Status fmi2GetString(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                         fmi2String value[]) {
    clpv_ctx *ctx = instance(c);
    int s;
    if (ctx == NULL) return fmi2Error;
    /* the C runtime has no String variables (the exporter refuses models with them) */
    if ((s = prepare_get(ctx, "fmi2GetString", CLPV_STRING, vr, nvr, value)) != 0) return (fmi2Status)s;
    return fmi2OK;
}

fmi2Status fmi2SetReal(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                       const fmi2Real value[]) {
    clpv_ctx *ctx = instance(c);
    char a[CLPV_NUM];
    size_t i;
    int s;
    if (ctx == NULL) return fmi2Error;
    if ((s = prepare_set(ctx, "fmi2SetReal", CLPV_REAL, vr, nvr, value)) != 0) return (fmi2Status)s;
    for (i = 0; i < nvr; i++)
        if (!isfinite(value[i]))
            return fail(ctx, "fmi2SetReal: value %s for '%s' is not finite; nothing was set",
                        clpv_fmt(a, value[i]), var_of(CLPV_REAL, vr[i])->name);
    for (i = 0; i < nvr; i++) ctx->values.real[vr[i]] = value[i];
    ctx->outputs_dirty = 1;
    clpv_model_inputs_changed(ctx->model);
    return fmi2OK;
}

fmi2Status fmi2SetInteger(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                          const fmi2Integer value[]) {
    clpv_ctx *ctx = instance(c);
    size_t i;
    int s;
    if (ctx == NULL) return fmi2Error;
    if ((s = prepare_set(ctx, "fmi2SetInteger", CLPV_INTEGER, vr, nvr, value)) != 0) return (fmi2Status)s;
    for (i = 0; i < nvr; i++) ctx->values.integer[vr[i]] = value[i];
    ctx->outputs_dirty = 1;
    clpv_model_inputs_changed(ctx->model);
    return fmi2OK;
}

fmi2Status fmi2SetBoolean(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                          const fmi2Boolean value[]) {
    clpv_ctx *ctx = instance(c);
    size_t i;
    int s;
    if (ctx == NULL) return fmi2Error;
    if ((s = prepare_set(ctx, "fmi2SetBoolean", CLPV_BOOLEAN, vr, nvr, value)) != 0) return (fmi2Status)s;
    for (i = 0; i < nvr; i++)
        if (value[i] != 0 && value[i] != 1)
            return fail(ctx, "fmi2SetBoolean: %d is neither true (1) nor false (0); nothing was set", value[i]);
    for (i = 0; i < nvr; i++) ctx->values.boolean[vr[i]] = value[i];
    ctx->outputs_dirty = 1;
    clpv_model_inputs_changed(ctx->model);
    return fmi2OK;
}

fmi2Status fmi2SetString(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                         const fmi2String value[]) {
    clpv_ctx *ctx = instance(c);
    int s;
    if (ctx == NULL) return fmi2Error;
    if ((s = prepare_set(ctx, "fmi2SetString", CLPV_STRING, vr, nvr, value)) != 0) return (fmi2Status)s;
    return fmi2OK;
}

/* ------------------------------------------------------------------------------------------
 * FMU state: get, set, free, serialise (the layout of src/fmi/state.rs, so that a state
 * serialised by one build is read by the other) */

static const char *const ST_GET = "fmi2GetFMUstate", *const ST_SET = "fmi2SetFMUstate",
                         *const ST_FREE = "fmi2FreeFMUstate",
                         *const ST_SIZE = "fmi2SerializedFMUstateSize",
                         *const ST_SER = "fmi2SerializeFMUstate",
                         *const ST_DES = "fmi2DeSerializeFMUstate";

static clpv_saved *own_state(clpv_ctx *ctx, const char *fn, fmi2FMUstate p) {
    clpv_saved *s;
    for (s = ctx->saved; s != NULL; s = s->next)
        if ((void *)s == p) return s;
    fail(ctx, "%s: the FMU state %p was not created by this instance (or was freed)", fn, p);
    return NULL;
}

/* a new saved state holding a copy of the instance; NULL (logged) when out of memory */
static clpv_saved *new_saved(clpv_ctx *ctx, const char *fn) {
    clpv_saved *s = (clpv_saved *)clpv_alloc(ctx, 1, sizeof *s);
    if (s != NULL) s->model = (clpv_model *)clpv_alloc(ctx, 1, clpv_model_size);
    if (s == NULL || s->model == NULL) {
        clpv_release(ctx, s);
        fail(ctx, "%s: out of memory", fn);
        return NULL;
    }
    clpv_model_fresh(s->model);
    s->magic = CLPV_STATE_MAGIC;
    return s;
}

/* stores `s` in *out: a new state when *out is NULL, else over the one there */
static fmi2Status store_state(clpv_ctx *ctx, const char *fn, fmi2FMUstate *out, clpv_saved *s) {
    if (*out == NULL) {
        s->next = ctx->saved;
        ctx->saved = s;
        *out = s;
    } else {
        clpv_saved *old = own_state(ctx, fn, *out), *keep;
        if (old == NULL) {
            free_saved(ctx, s);
            return fmi2Error;
        }
        keep = old->next;
        clpv_model_release(ctx, old->model);
        clpv_release(ctx, old->model);
        *old = *s;
        old->next = keep;
        clpv_release(ctx, s);
    }
    return fmi2OK;
}

fmi2Status fmi2GetFMUstate(fmi2Component c, fmi2FMUstate *FMUstate) {
    clpv_ctx *ctx = instance(c);
    clpv_saved *s;
    int st;
    if (ctx == NULL) return fmi2Error;
    if ((st = check_state(ctx, CLPV_CALL_FMUSTATE, ST_GET)) != 0) return (fmi2Status)st;
    if (FMUstate == NULL) return fail(ctx, "%s: FMUstate is NULL", ST_GET);
    if ((s = new_saved(ctx, ST_GET)) == NULL) return fmi2Error;
    if (clpv_model_copy(ctx, s->model, ctx->model) != CLPV_OK) {
        free_saved(ctx, s);
        return fail(ctx, "%s: out of memory", ST_GET);
    }
    s->state = ctx->state;
    s->time = ctx->time;
    s->start_time = ctx->start_time;
    s->stop_time = ctx->stop_time;
    s->has_stop = ctx->has_stop;
    s->outputs_dirty = ctx->outputs_dirty;
    s->values = ctx->values;
    return store_state(ctx, ST_GET, FMUstate, s);
}

fmi2Status fmi2SetFMUstate(fmi2Component c, fmi2FMUstate FMUstate) {
    clpv_ctx *ctx = instance(c);
    clpv_saved *s;
    clpv_model *m;
    int st;
    if (ctx == NULL) return fmi2Error;
    if ((st = check_state(ctx, CLPV_CALL_FMUSTATE, ST_SET)) != 0) return (fmi2Status)st;
    if ((s = own_state(ctx, ST_SET, FMUstate)) == NULL) return fmi2Error;
    m = (clpv_model *)clpv_alloc(ctx, 1, clpv_model_size);
    if (m == NULL || clpv_model_copy(ctx, m, s->model) != CLPV_OK) {
        clpv_release(ctx, m);
        return fail(ctx, "%s: out of memory", ST_SET);
    }
    clpv_model_release(ctx, ctx->model);
    clpv_release(ctx, ctx->model);
    ctx->model = m;
    ctx->state = s->state;
    ctx->time = s->time;
    ctx->start_time = s->start_time;
    ctx->stop_time = s->stop_time;
    ctx->has_stop = s->has_stop;
    ctx->outputs_dirty = s->outputs_dirty;
    ctx->values = s->values;
    return fmi2OK;
}

fmi2Status fmi2FreeFMUstate(fmi2Component c, fmi2FMUstate *FMUstate) {
    clpv_ctx *ctx = instance(c);
    clpv_saved *s, **pp;
    int st;
    if (ctx == NULL) return fmi2Error;
    if ((st = check_state(ctx, CLPV_CALL_FMUSTATE, ST_FREE)) != 0) return (fmi2Status)st;
    if (FMUstate == NULL) return fail(ctx, "%s: FMUstate is NULL", ST_FREE);
    if (*FMUstate == NULL) return fmi2OK;
    if ((s = own_state(ctx, ST_FREE, *FMUstate)) == NULL) return fmi2Error;
    for (pp = &ctx->saved; *pp != s; pp = &(*pp)->next) {
    }
    *pp = s->next;
    free_saved(ctx, s);
    *FMUstate = NULL;
    return fmi2OK;
}

/* --- SHA-256 (FIPS 180-4), for the blob's checksum --- */
static uint32_t ror(uint32_t x, int n) { return (x >> n) | (x << (32 - n)); }

static void sha256(const unsigned char *data, size_t len, unsigned char out[32]) {
    static const uint32_t K[64] = {
        0x428a2f98u, 0x71374491u, 0xb5c0fbcfu, 0xe9b5dba5u, 0x3956c25bu, 0x59f111f1u, 0x923f82a4u,
        0xab1c5ed5u, 0xd807aa98u, 0x12835b01u, 0x243185beu, 0x550c7dc3u, 0x72be5d74u, 0x80deb1feu,
        0x9bdc06a7u, 0xc19bf174u, 0xe49b69c1u, 0xefbe4786u, 0x0fc19dc6u, 0x240ca1ccu, 0x2de92c6fu,
        0x4a7484aau, 0x5cb0a9dcu, 0x76f988dau, 0x983e5152u, 0xa831c66du, 0xb00327c8u, 0xbf597fc7u,
        0xc6e00bf3u, 0xd5a79147u, 0x06ca6351u, 0x14292967u, 0x27b70a85u, 0x2e1b2138u, 0x4d2c6dfcu,
        0x53380d13u, 0x650a7354u, 0x766a0abbu, 0x81c2c92eu, 0x92722c85u, 0xa2bfe8a1u, 0xa81a664bu,
        0xc24b8b70u, 0xc76c51a3u, 0xd192e819u, 0xd6990624u, 0xf40e3585u, 0x106aa070u, 0x19a4c116u,
        0x1e376c08u, 0x2748774cu, 0x34b0bcb5u, 0x391c0cb3u, 0x4ed8aa4au, 0x5b9cca4fu, 0x682e6ff3u,
        0x748f82eeu, 0x78a5636fu, 0x84c87814u, 0x8cc70208u, 0x90befffau, 0xa4506cebu, 0xbef9a3f7u,
        0xc67178f2u};
    uint32_t h[8] = {0x6a09e667u, 0xbb67ae85u, 0x3c6ef372u, 0xa54ff53au,
                     0x510e527fu, 0x9b05688cu, 0x1f83d9abu, 0x5be0cd19u};
    uint64_t bits = (uint64_t)len * 8u;
    size_t total = ((len + 9 + 63) / 64) * 64, off;
    int i;
    for (off = 0; off < total; off += 64) {
        uint32_t w[64], a, b, c, d, e, f, g, hh;
        unsigned char blk[64];
        for (i = 0; i < 64; i++) {
            size_t p = off + (size_t)i;
            if (p < len) blk[i] = data[p];
            else if (p == len) blk[i] = 0x80;
            else if (p >= total - 8) blk[i] = (unsigned char)(bits >> (8 * (total - 1 - p)));
            else blk[i] = 0;
        }
        for (i = 0; i < 16; i++)
            w[i] = (uint32_t)blk[4 * i] << 24 | (uint32_t)blk[4 * i + 1] << 16 |
                   (uint32_t)blk[4 * i + 2] << 8 | (uint32_t)blk[4 * i + 3];
        for (i = 16; i < 64; i++) {
            uint32_t s0 = ror(w[i - 15], 7) ^ ror(w[i - 15], 18) ^ (w[i - 15] >> 3);
            uint32_t s1 = ror(w[i - 2], 17) ^ ror(w[i - 2], 19) ^ (w[i - 2] >> 10);
            w[i] = w[i - 16] + s0 + w[i - 7] + s1;
        }
        a = h[0]; b = h[1]; c = h[2]; d = h[3]; e = h[4]; f = h[5]; g = h[6]; hh = h[7];
        for (i = 0; i < 64; i++) {
            uint32_t t1 = hh + (ror(e, 6) ^ ror(e, 11) ^ ror(e, 25)) + ((e & f) ^ (~e & g)) + K[i] + w[i];
            uint32_t t2 = (ror(a, 2) ^ ror(a, 13) ^ ror(a, 22)) + ((a & b) ^ (a & c) ^ (b & c));
            hh = g; g = f; f = e; e = d + t1; d = c; c = b; b = a; a = t1 + t2;
        }
        h[0] += a; h[1] += b; h[2] += c; h[3] += d; h[4] += e; h[5] += f; h[6] += g; h[7] += hh;
    }
    for (i = 0; i < 32; i++) out[i] = (unsigned char)(h[i / 4] >> (24 - 8 * (i % 4)));
}

/* the blob is written little-endian whatever the host */
typedef struct {
    unsigned char *buf; /* NULL: only count */
    size_t pos;
} writer;

static void w_bytes(writer *w, const void *p, size_t n) {
    if (w->buf != NULL) memcpy(w->buf + w->pos, p, n);
    w->pos += n;
}
static void w_u8(writer *w, unsigned x) {
    unsigned char b = (unsigned char)x;
    w_bytes(w, &b, 1);
}
static void w_u32(writer *w, uint32_t x) {
    unsigned char b[4];
    int i;
    for (i = 0; i < 4; i++) b[i] = (unsigned char)(x >> (8 * i));
    w_bytes(w, b, 4);
}
static void w_u64(writer *w, uint64_t x) {
    unsigned char b[8];
    int i;
    for (i = 0; i < 8; i++) b[i] = (unsigned char)(x >> (8 * i));
    w_bytes(w, b, 8);
}
static void w_f64(writer *w, double x) {
    uint64_t u;
    memcpy(&u, &x, 8);
    w_u64(w, u);
}

static const char CLPV_STATE_TAG[8] = {'C', 'L', 'P', 'V', 'S', 'T', 'A', 'T'};
#define CLPV_STATE_FORMAT 1u

/* writes the blob of `s` (or only counts it when out is NULL); the internal state in tmp */
static size_t write_blob(const clpv_saved *s, unsigned char *out, double *internal, size_t ni) {
    writer w;
    size_t i, glen = strlen(CLPV_GUID);
    w.buf = out;
    w.pos = 0;
    w_bytes(&w, CLPV_STATE_TAG, 8);
    w_u32(&w, CLPV_STATE_FORMAT);
    w_u32(&w, (uint32_t)glen);
    w_bytes(&w, CLPV_GUID, glen);
    w_u8(&w, (unsigned)s->state);
    w_f64(&w, s->time);
    w_f64(&w, s->start_time);
    w_u8(&w, (unsigned)s->has_stop);
    w_f64(&w, s->has_stop ? s->stop_time : 0.0);
    w_u8(&w, (unsigned)s->outputs_dirty);
    w_u32(&w, CLPV_N_REAL);
    for (i = 0; i < CLPV_N_REAL; i++) w_f64(&w, s->values.real[i]);
    w_u32(&w, CLPV_N_INTEGER);
    for (i = 0; i < CLPV_N_INTEGER; i++) w_u32(&w, (uint32_t)s->values.integer[i]);
    w_u32(&w, CLPV_N_BOOLEAN);
    for (i = 0; i < CLPV_N_BOOLEAN; i++) w_u8(&w, (unsigned)s->values.boolean[i]);
    w_u32(&w, 0); /* String values */
    w_u32(&w, (uint32_t)ni);
    if (internal != NULL)
        for (i = 0; i < ni; i++) w_f64(&w, internal[i]);
    else
        w.pos += 8 * ni;
    if (out != NULL) {
        unsigned char sum[32];
        sha256(out, w.pos, sum);
        memcpy(out + w.pos, sum, 8);
    }
    return w.pos + 8;
}

fmi2Status fmi2SerializedFMUstateSize(fmi2Component c, fmi2FMUstate FMUstate, size_t *size) {
    clpv_ctx *ctx = instance(c);
    clpv_saved *s;
    int st;
    if (ctx == NULL) return fmi2Error;
    if ((st = check_state(ctx, CLPV_CALL_FMUSTATE, ST_SIZE)) != 0) return (fmi2Status)st;
    if (size == NULL) return fail(ctx, "%s: size is NULL", ST_SIZE);
    if ((s = own_state(ctx, ST_SIZE, FMUstate)) == NULL) return fmi2Error;
    *size = write_blob(s, NULL, NULL, clpv_model_internal_len(s->model));
    return fmi2OK;
}

fmi2Status fmi2SerializeFMUstate(fmi2Component c, fmi2FMUstate FMUstate, fmi2Byte serializedState[],
                                 size_t size) {
    clpv_ctx *ctx = instance(c);
    clpv_saved *s;
    size_t need, ni;
    double *internal;
    int st;
    if (ctx == NULL) return fmi2Error;
    if ((st = check_state(ctx, CLPV_CALL_FMUSTATE, ST_SER)) != 0) return (fmi2Status)st;
    if ((s = own_state(ctx, ST_SER, FMUstate)) == NULL) return fmi2Error;
    ni = clpv_model_internal_len(s->model);
    need = write_blob(s, NULL, NULL, ni);
    if (size != need)
        return fail(ctx, "%s: buffer size %lu differs from %s = %lu", ST_SER, (unsigned long)size,
                    ST_SIZE, (unsigned long)need);
    if ((st = count_arg(ctx, ST_SER, "serializedState", serializedState, size)) != 0) return (fmi2Status)st;
    internal = (double *)clpv_alloc(ctx, ni, sizeof(double));
    if (internal == NULL) return fail(ctx, "%s: out of memory", ST_SER);
    clpv_model_internal(s->model, internal);
    write_blob(s, (unsigned char *)serializedState, internal, ni);
    clpv_release(ctx, internal);
    return fmi2OK;
}

typedef struct {
    const unsigned char *buf;
    size_t len, pos;
    char *err;
    size_t n;
} reader;

static int r_take(reader *r, size_t k, const unsigned char **p) {
    if (r->len - r->pos < k) {
        snprintf(r->err, r->n, "truncated: needs %lu more bytes at offset %lu", (unsigned long)k,
                 (unsigned long)r->pos);
        return 0;
    }
    *p = r->buf + r->pos;
    r->pos += k;
    return 1;
}
static int r_u8(reader *r, unsigned *x) {
    const unsigned char *p;
    if (!r_take(r, 1, &p)) return 0;
    *x = p[0];
    return 1;
}
static int r_u32(reader *r, uint32_t *x) {
    const unsigned char *p;
    int i;
    if (!r_take(r, 4, &p)) return 0;
    *x = 0;
    for (i = 3; i >= 0; i--) *x = *x << 8 | p[i];
    return 1;
}
static int r_f64(reader *r, double *x) {
    const unsigned char *p;
    uint64_t u = 0;
    int i;
    if (!r_take(r, 8, &p)) return 0;
    for (i = 7; i >= 0; i--) u = u << 8 | p[i];
    memcpy(x, &u, 8);
    return 1;
}
static int r_count(reader *r, const char *what, uint32_t expected) {
    uint32_t k;
    if (!r_u32(r, &k)) return 0;
    if (k != expected) {
        snprintf(r->err, r->n, "%s: the blob holds %lu, this model has %lu", what, (unsigned long)k,
                 (unsigned long)expected);
        return 0;
    }
    return 1;
}

/* parses and validates a blob into s (fresh, model not initialised); 0 with err on failure */
static int read_blob(clpv_ctx *ctx, const unsigned char *b, size_t size, clpv_saved *s, char *err,
                     size_t n) {
    reader r;
    unsigned char sum[32];
    uint32_t version, glen, ni;
    unsigned u, has_stop, dirty;
    const unsigned char *p;
    double stop, *internal;
    size_t i;
    int ok;
    if (size < 8 + 4 + 8) {
        snprintf(err, n, "%lu bytes is too short to be a serialised FMU state", (unsigned long)size);
        return 0;
    }
    if (memcmp(b, CLPV_STATE_TAG, 8) != 0) {
        snprintf(err, n, "not a serialised state of a cluster-lpv FMU (bad magic)");
        return 0;
    }
    r.buf = b;
    r.len = size - 8;
    r.pos = 8;
    r.err = err;
    r.n = n;
    if (!r_u32(&r, &version)) return 0;
    if (version != CLPV_STATE_FORMAT) {
        snprintf(err, n, "serialised state format version %lu, this FMU reads version %u",
                 (unsigned long)version, CLPV_STATE_FORMAT);
        return 0;
    }
    sha256(b, size - 8, sum);
    if (memcmp(sum, b + size - 8, 8) != 0) {
        snprintf(err, n, "checksum mismatch: the serialised state is corrupted");
        return 0;
    }
    if (!r_u32(&r, &glen) || !r_take(&r, glen, &p)) return 0;
    if (glen != strlen(CLPV_GUID) || memcmp(p, CLPV_GUID, glen) != 0) {
        snprintf(err, n, "the state belongs to the model with GUID %.*s, not to this one (%s)",
                 (int)(glen > 200 ? 200 : glen), (const char *)p, CLPV_GUID);
        return 0;
    }
    if (!r_u8(&r, &u)) return 0;
    if (u >= CLPV_N_STATES) {
        snprintf(err, n, "invalid state-machine state");
        return 0;
    }
    s->state = (int)u;
    if (!r_f64(&r, &s->time) || !r_f64(&r, &s->start_time) || !r_u8(&r, &has_stop) ||
        !r_f64(&r, &stop) || !r_u8(&r, &dirty))
        return 0;
    s->has_stop = has_stop != 0;
    s->stop_time = s->has_stop ? stop : 0.0;
    s->outputs_dirty = dirty != 0;
    if (!r_count(&r, "Real values", CLPV_N_REAL)) return 0;
    for (i = 0; i < CLPV_N_REAL; i++)
        if (!r_f64(&r, &s->values.real[i])) return 0;
    if (!r_count(&r, "Integer values", CLPV_N_INTEGER)) return 0;
    for (i = 0; i < CLPV_N_INTEGER; i++) {
        uint32_t x;
        if (!r_u32(&r, &x)) return 0;
        s->values.integer[i] = (int32_t)x;
    }
    if (!r_count(&r, "Boolean values", CLPV_N_BOOLEAN)) return 0;
    for (i = 0; i < CLPV_N_BOOLEAN; i++) {
        if (!r_u8(&r, &u)) return 0;
        s->values.boolean[i] = u != 0;
    }
    if (!r_count(&r, "String values", CLPV_N_STRING)) return 0;
    if (!r_u32(&r, &ni)) return 0;
    if (ni > r.len / 8) {
        snprintf(err, n, "internal state length %lu exceeds the blob", (unsigned long)ni);
        return 0;
    }
    internal = (double *)clpv_alloc(ctx, ni, sizeof(double));
    if (internal == NULL) {
        snprintf(err, n, "out of memory");
        return 0;
    }
    ok = 1;
    for (i = 0; i < ni && ok; i++) ok = r_f64(&r, &internal[i]);
    if (ok && r.pos != r.len) {
        snprintf(err, n, "%lu unexpected bytes after the state", (unsigned long)(r.len - r.pos));
        ok = 0;
    }
    if (ok) {
        int initialized = s->state == CLPV_ST_STEPCOMPLETE || s->state == CLPV_ST_STEPFAILED ||
                          s->state == CLPV_ST_TERMINATED;
        ok = clpv_model_set_internal(ctx, s->model, &s->values, internal, ni, initialized, err, n) ==
             CLPV_OK;
    }
    clpv_release(ctx, internal);
    return ok;
}

fmi2Status fmi2DeSerializeFMUstate(fmi2Component c, const fmi2Byte serializedState[], size_t size,
                                   fmi2FMUstate *FMUstate) {
    clpv_ctx *ctx = instance(c);
    clpv_saved *s;
    int st;
    if (ctx == NULL) return fmi2Error;
    if ((st = check_state(ctx, CLPV_CALL_FMUSTATE, ST_DES)) != 0) return (fmi2Status)st;
    if (FMUstate == NULL) return fail(ctx, "%s: FMUstate is NULL", ST_DES);
    if ((st = count_arg(ctx, ST_DES, "serializedState", serializedState, size)) != 0) return (fmi2Status)st;
    if (size == 0) return fail(ctx, "%s: 0 bytes is too short to be a serialised FMU state", ST_DES);
    if ((s = new_saved(ctx, ST_DES)) == NULL) return fmi2Error;
    if (!read_blob(ctx, (const unsigned char *)serializedState, size, s, ctx->err, sizeof ctx->err)) {
        free_saved(ctx, s);
        return fail(ctx, "%s: %s", ST_DES, ctx->err);
    }
    return store_state(ctx, ST_DES, FMUstate, s);
}

/* ------------------------------------------------------------------------------------------
 * derivatives: not provided (capability flags false in the model description) */

fmi2Status fmi2GetDirectionalDerivative(fmi2Component c, const fmi2ValueReference vUnknown_ref[],
                                        size_t nUnknown, const fmi2ValueReference vKnown_ref[],
                                        size_t nKnown, const fmi2Real dvKnown[], fmi2Real dvUnknown[]) {
    clpv_ctx *ctx = instance(c);
    int s;
    (void)vUnknown_ref; (void)nUnknown; (void)vKnown_ref; (void)nKnown; (void)dvKnown; (void)dvUnknown;
    if (ctx == NULL) return fmi2Error;
    if ((s = check_state(ctx, CLPV_CALL_DIRECTIONALDERIVATIVE, "fmi2GetDirectionalDerivative")) != 0)
        return (fmi2Status)s;
    return fail(ctx, "fmi2GetDirectionalDerivative: not provided (providesDirectionalDerivative = false)");
}

fmi2Status fmi2SetRealInputDerivatives(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                                       const fmi2Integer order[], const fmi2Real value[]) {
    clpv_ctx *ctx = instance(c);
    int s;
    (void)vr; (void)nvr; (void)order; (void)value;
    if (ctx == NULL) return fmi2Error;
    if ((s = check_state(ctx, CLPV_CALL_SETREALINPUTDERIVATIVES, "fmi2SetRealInputDerivatives")) != 0)
        return (fmi2Status)s;
    return fail(ctx, "fmi2SetRealInputDerivatives: not supported (canInterpolateInputs = false); inputs are held over each step");
}

fmi2Status fmi2GetRealOutputDerivatives(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                                        const fmi2Integer order[], fmi2Real value[]) {
    clpv_ctx *ctx = instance(c);
    int s;
    (void)vr; (void)nvr; (void)order; (void)value;
    if (ctx == NULL) return fmi2Error;
    if ((s = check_state(ctx, CLPV_CALL_GETREALOUTPUTDERIVATIVES, "fmi2GetRealOutputDerivatives")) != 0)
        return (fmi2Status)s;
    return fail(ctx, "fmi2GetRealOutputDerivatives: not supported (maxOutputDerivativeOrder = 0)");
}

/* ------------------------------------------------------------------------------------------
 * stepping and status */

fmi2Status fmi2DoStep(fmi2Component c, fmi2Real currentCommunicationPoint,
                      fmi2Real communicationStepSize, fmi2Boolean noSetFMUStatePriorToCurrentPoint) {
    clpv_ctx *ctx = instance(c);
    const char *fn = "fmi2DoStep";
    double t = currentCommunicationPoint, h = communicationStepSize, tol;
    char a[CLPV_NUM], b[CLPV_NUM], d[CLPV_NUM];
    int s;
    if (ctx == NULL) return fmi2Error;
    if ((s = check_state(ctx, CLPV_CALL_DOSTEP, fn)) != 0) return (fmi2Status)s;
    if (log_enabled(ctx, "logCalls")) /* the numbers are only formatted when logged: a hot path */
        log_call(ctx, "%s(currentCommunicationPoint=%s, communicationStepSize=%s, noSetFMUStatePriorToCurrentPoint=%s)",
                 fn, clpv_fmt(a, t), clpv_fmt(b, h), noSetFMUStatePriorToCurrentPoint ? "true" : "false");
    if (!(h > 0.0 && isfinite(h)))
        return fail(ctx, "%s: communicationStepSize = %s must be finite and > 0", fn, clpv_fmt(a, h));
    tol = CLPV_TIME_RTOL * (fabs(ctx->time) > 1.0 ? fabs(ctx->time) : 1.0);
    if (!(isfinite(t) && fabs(t - ctx->time) <= tol))
        return fail(ctx, "%s: currentCommunicationPoint = %s does not match the instance's time %s", fn,
                    clpv_fmt(a, t), clpv_fmt(b, ctx->time));
    if (ctx->has_stop) {
        double stop = ctx->stop_time;
        double tol_stop = CLPV_TIME_RTOL * (fabs(stop) > 1.0 ? fabs(stop) : 1.0);
        if (ctx->time + h > stop + tol_stop)
            return fail(ctx, "%s: a step of %s from %s goes past the stop time %s declared in fmi2SetupExperiment",
                        fn, clpv_fmt(a, h), clpv_fmt(b, ctx->time), clpv_fmt(d, stop));
    }
    /* the outputs stay marked stale: the step writes them, a discarded step does not */
    if (ctx->outputs_dirty &&
        clpv_model_prepare_step(ctx, ctx->model, &ctx->values, ctx->err, sizeof ctx->err) != CLPV_OK)
        return fail(ctx, "%s: %s", fn, ctx->err);
    s = clpv_model_do_step(ctx, ctx->model, &ctx->values, ctx->time, h, ctx->err, sizeof ctx->err);
    if (s == CLPV_DISCARD) {
        ctx->state = CLPV_ST_STEPFAILED;
        ctx->last_step_status = fmi2Discard;
        return fmi2Discard;
    }
    if (s == CLPV_OK || s == CLPV_WARNING) {
        ctx->time += h;
        ctx->outputs_dirty = 0;
        ctx->last_step_status = s;
        return (fmi2Status)s;
    }
    snprintf(ctx->msg, sizeof ctx->msg, "%s at t = %s: %s", fn, clpv_fmt(a, ctx->time), ctx->err);
    clpv_log(ctx, CLPV_ERROR, "logStatusError", ctx->msg);
    ctx->state = CLPV_ST_STEPFAILED;
    ctx->last_step_status = fmi2Error;
    return fmi2Error;
}

fmi2Status fmi2CancelStep(fmi2Component c) {
    clpv_ctx *ctx = instance(c);
    int s;
    if (ctx == NULL) return fmi2Error;
    if ((s = check_state(ctx, CLPV_CALL_CANCELSTEP, "fmi2CancelStep")) != 0) return (fmi2Status)s;
    return fmi2OK;
}

fmi2Status fmi2GetStatus(fmi2Component c, const fmi2StatusKind kind, fmi2Status *value) {
    clpv_ctx *ctx = instance(c);
    int s;
    if (ctx == NULL) return fmi2Error;
    if ((s = check_state(ctx, CLPV_CALL_GETSTATUS, "fmi2GetStatus")) != 0) return (fmi2Status)s;
    if (value == NULL) return fail(ctx, "fmi2GetStatus: value is NULL");
    if (kind != fmi2DoStepStatus)
        return fail(ctx, "fmi2GetStatus: status kind %d has no fmi2Status value (only fmi2DoStepStatus)", (int)kind);
    *value = (fmi2Status)ctx->last_step_status;
    return fmi2OK;
}

fmi2Status fmi2GetRealStatus(fmi2Component c, const fmi2StatusKind kind, fmi2Real *value) {
    clpv_ctx *ctx = instance(c);
    int s;
    if (ctx == NULL) return fmi2Error;
    if ((s = check_state(ctx, CLPV_CALL_GETSTATUS, "fmi2GetRealStatus")) != 0) return (fmi2Status)s;
    if (value == NULL) return fail(ctx, "fmi2GetRealStatus: value is NULL");
    if (kind != fmi2LastSuccessfulTime)
        return fail(ctx, "fmi2GetRealStatus: status kind %d has no Real value (only fmi2LastSuccessfulTime)", (int)kind);
    *value = ctx->time;
    return fmi2OK;
}

fmi2Status fmi2GetIntegerStatus(fmi2Component c, const fmi2StatusKind kind, fmi2Integer *value) {
    clpv_ctx *ctx = instance(c);
    int s;
    (void)value;
    if (ctx == NULL) return fmi2Error;
    if ((s = check_state(ctx, CLPV_CALL_GETSTATUS, "fmi2GetIntegerStatus")) != 0) return (fmi2Status)s;
    return fail(ctx, "fmi2GetIntegerStatus: status kind %d has no Integer value in FMI 2.0", (int)kind);
}

fmi2Status fmi2GetBooleanStatus(fmi2Component c, const fmi2StatusKind kind, fmi2Boolean *value) {
    clpv_ctx *ctx = instance(c);
    int s;
    if (ctx == NULL) return fmi2Error;
    if ((s = check_state(ctx, CLPV_CALL_GETSTATUS, "fmi2GetBooleanStatus")) != 0) return (fmi2Status)s;
    if (value == NULL) return fail(ctx, "fmi2GetBooleanStatus: value is NULL");
    if (kind != fmi2Terminated)
        return fail(ctx, "fmi2GetBooleanStatus: status kind %d has no Boolean value (only fmi2Terminated)", (int)kind);
    *value = fmi2False; /* the plant never ends the simulation itself */
    return fmi2OK;
}

fmi2Status fmi2GetStringStatus(fmi2Component c, const fmi2StatusKind kind, fmi2String *value) {
    clpv_ctx *ctx = instance(c);
    int s;
    (void)value;
    if (ctx == NULL) return fmi2Error;
    if ((s = check_state(ctx, CLPV_CALL_GETSTATUS, "fmi2GetStringStatus")) != 0) return (fmi2Status)s;
    return fail(ctx, "fmi2GetStringStatus: status kind %d: there is no pending asynchronous step (fmi2DoStep never returns fmi2Pending)", (int)kind);
}
