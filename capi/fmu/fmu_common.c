/*
 * fmu_common.c -- the part of a pymoorfem FMU binary shared by FMI 2 and FMI 3.
 *
 * #included by the C source pymoorfem.fmu_build gives to cffi's set_source(), after
 * embed_common.c (interpreter start-up) and before the version-specific exports (fmi2.c or
 * fmi3.c).  It defines the instance struct handed to the host as fmi2Component / fmi3Instance:
 * the Python-side id plus what C needs to log on its own (logger, environment, instance name),
 * so that errors can be reported even when the embedded Python is unusable.
 *
 * The version file must define
 *     void pmf_log(pmf_instance *inst, int status, const char *category, const char *message);
 * which calls the host's logger ("%s" as the format in FMI 2, never the message itself).
 * Messages with status OK are passed on only when logging is on; warnings and errors always.
 */
#include <stdarg.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define PMF_MAGIC 0x504d4655u /* "PMFU" */

typedef void (*pmf_fnptr)(void);

typedef struct pmf_instance {
    uint64_t id;                  /* key of the Python-side instance (0 until registered) */
    int logging_on;
    double last_successful_time;  /* fmi2GetRealStatus(fmi2LastSuccessfulTime), fmi3DoStep */
    char *name;
    uint32_t magic;
    int fmi_version;
    void *env;                    /* componentEnvironment / instanceEnvironment */
    pmf_fnptr logger;             /* fmi2CallbackLogger / fmi3LogMessageCallback, cast back on use */
} pmf_instance;

void pmf_log(pmf_instance *inst, int status, const char *category, const char *message);

static void pmf_logf(pmf_instance *inst, int status, const char *category, const char *fmt, ...)
{
    char buf[2048];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(buf, sizeof buf, fmt, ap);
    va_end(ap);
    pmf_log(inst, status, category, buf);
}

static pmf_instance *pmf_new(const char *name, int fmi_version, int logging_on, void *env, pmf_fnptr logger)
{
    pmf_instance *inst = (pmf_instance *)calloc(1, sizeof *inst);
    if (!inst)
        return NULL;
    inst->name = strdup(name ? name : "");
    if (!inst->name) {
        free(inst);
        return NULL;
    }
    inst->magic = PMF_MAGIC;
    inst->fmi_version = fmi_version;
    inst->logging_on = logging_on ? 1 : 0;
    inst->env = env;
    inst->logger = logger;
    return inst;
}

static void pmf_delete(pmf_instance *inst)
{
    if (!inst)
        return;
    inst->magic = 0;
    free(inst->name);
    free(inst);
}

/* 0 when inst is a live instance and Python is usable, else the status to return. */
static int pmf_check(void *ptr, const char *function)
{
    pmf_instance *inst = (pmf_instance *)ptr;
    if (!inst || inst->magic != PMF_MAGIC || inst->fmi_version != PMF_FMI_VERSION) {
        fprintf(stderr, "%s: %s called with %s instance pointer %p\n", EMB_PRODUCT, function,
                inst ? "an invalid" : "a NULL", ptr);
        fflush(stderr);
        return 3;
    }
    if (emb_ensure() != 0) {
        pmf_logf(inst, 4, "logStatusFatal", "%s: the embedded Python is unusable: %s", function, emb_error());
        return 4;
    }
    return 0;
}

/* Logs that a pointer argument is NULL and returns Error. */
static int pmf_null(pmf_instance *inst, const char *function, const char *argument)
{
    pmf_logf(inst, 3, "logStatusError", "%s: %s is NULL", function, argument);
    return 3;
}

/* Body of every generated stub: the function exists (hosts look them all up) but is not supported. */
static int pmf_unsupported(void *ptr, const char *function)
{
    pmf_instance *inst = (pmf_instance *)ptr;
    if (!inst || inst->magic != PMF_MAGIC) {
        fprintf(stderr, "%s: %s is not supported by this FMU\n", EMB_PRODUCT, function);
        fflush(stderr);
        return 3;
    }
    pmf_logf(inst, 3, "logStatusError", "%s is not supported by this FMU (%s)", function, PMF_MODEL_IDENTIFIER);
    return 3;
}
