/*
 * embed_common.c -- start-up preamble shared by pymoorfem's cffi-embedded
 * libraries (libmoordyn.so.2 now, the FMU binaries later).
 *
 * It is #included into the C source given to cffi's set_source(), after
 * cffi's own headers (so Python.h and cffi_start_python() are visible).
 * Before including it, define
 *
 *     #define EMB_PRODUCT "pymoorfem libmoordyn"      (name used in messages)
 *     static const char EMB_DEFAULT_PYTHON[] = "...";  (baked interpreter, may be "")
 *     #define EMB_PYTHON_ENV "PYMOORFEM_PYTHON"        (override variable)
 *
 * and call emb_ensure() at the top of every exported function: it returns 0
 * when the embedded Python is usable and -1 otherwise (the reason is printed
 * once to stderr and kept in emb_error()).  What it does, exactly once per
 * process (pthread_once):
 *
 *  1. version guard: the running libpython must have the MAJOR.MINOR this
 *     library was compiled for (a mismatch would hang inside cffi);
 *  2. if no interpreter is running yet (non-Python host), start one with
 *     Py_InitializeFromConfig(), program_name = the interpreter found by
 *     emb_find_python(), no signal handlers, no argv parsing; errors come back
 *     as a PyStatus instead of killing the host; the GIL is then released;
 *  3. cffi_start_python(): imports _cffi_backend and runs the init code.
 *
 * Interpreter discovery (emb_find_python):
 *  a. $EMB_PYTHON_ENV if set and non-empty (it must exist: a wrong explicit
 *     setting is an error, never silently replaced by another Python);
 *  b. EMB_DEFAULT_PYTHON, the abspath (not realpath, which would lose the
 *     venv) of sys.executable at build time, if it still exists (FMUs bake
 *     "" unless asked: they must run where they are taken, not where built);
 *  c. the first directory above this library's own file that holds a
 *     pyvenv.cfg, using its bin/python;
 *  d. the active virtual environment's $VIRTUAL_ENV/bin/python;
 *  e. the first python3, then python, on $PATH;
 *  f. none: Python falls back on its compiled-in prefix.
 * Whether pymoorfem can be imported there is the start-up code's to check
 * (and to say clearly when it cannot).
 *
 * A constructor also re-opens libpython with RTLD_GLOBAL (RTLD_NOLOAD), so that
 * C extension modules (_cffi_backend, numpy) resolve the Python C API even when
 * the host loaded this library with RTLD_LOCAL.
 */
#include <dlfcn.h>
#include <errno.h>
#include <limits.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#ifndef PATH_MAX
#define PATH_MAX 4096
#endif

__attribute__((constructor)) static void emb_promote_libpython(void)
{
    Dl_info info;
    if (dladdr((void*)&Py_IsInitialized, &info) && info.dli_fname)
        (void)dlopen(info.dli_fname, RTLD_NOW | RTLD_GLOBAL | RTLD_NOLOAD);
}

static pthread_once_t emb_once = PTHREAD_ONCE_INIT;
static int emb_status = -1;
static char emb_errbuf[1024] = "embedded Python not started";
static char emb_python[PATH_MAX];

static const char* emb_error(void) { return emb_errbuf; }

static int emb_is_executable(const char* path)
{
    struct stat sb;
    return path && *path && stat(path, &sb) == 0 && S_ISREG(sb.st_mode) && access(path, X_OK) == 0;
}

/* Walk up from this library's directory to the first one holding pyvenv.cfg. */
static int emb_find_venv_python(char* out, size_t size)
{
    Dl_info info;
    char dir[PATH_MAX], probe[PATH_MAX + 32];
    char* slash;
    if (!dladdr((void*)&emb_is_executable, &info) || !info.dli_fname)
        return 0;
    if (!realpath(info.dli_fname, dir))
        return 0;
    while ((slash = strrchr(dir, '/')) != NULL) {
        *slash = '\0';
        snprintf(probe, sizeof probe, "%s/pyvenv.cfg", *dir ? dir : "");
        if (access(probe, R_OK) == 0) {
            snprintf(probe, sizeof probe, "%s/bin/python", dir);
            if (emb_is_executable(probe)) {
                snprintf(out, size, "%s", probe);
                return 1;
            }
        }
        if (!*dir)
            break;
    }
    return 0;
}

/* The first executable NAME in a directory of $PATH. */
static int emb_find_on_path(const char* name, char* out, size_t size)
{
    const char* path = getenv("PATH");
    char probe[PATH_MAX];
    while (path && *path) {
        size_t len = strcspn(path, ":");
        if (len > 0 && len + strlen(name) + 2 < sizeof probe) {
            snprintf(probe, sizeof probe, "%.*s/%s", (int)len, path, name);
            if (emb_is_executable(probe)) {
                snprintf(out, size, "%s", probe);
                return 1;
            }
        }
        path += len;
        if (*path == ':')
            path++;
    }
    return 0;
}

/* Returns 1 with emb_python set, 0 if no interpreter was found (use the
 * default prefix), -1 on a bad explicit setting (emb_errbuf filled). */
static int emb_find_python(void)
{
    const char* env = getenv(EMB_PYTHON_ENV);
    if (env && *env) {
        if (!emb_is_executable(env)) {
            snprintf(emb_errbuf, sizeof emb_errbuf,
                     "%s=%s is not an executable Python interpreter", EMB_PYTHON_ENV, env);
            return -1;
        }
        snprintf(emb_python, sizeof emb_python, "%s", env);
        return 1;
    }
    if (emb_is_executable(EMB_DEFAULT_PYTHON)) {
        snprintf(emb_python, sizeof emb_python, "%s", EMB_DEFAULT_PYTHON);
        return 1;
    }
    if (emb_find_venv_python(emb_python, sizeof emb_python))
        return 1;
    env = getenv("VIRTUAL_ENV");
    if (env && *env) {
        char probe[PATH_MAX];
        snprintf(probe, sizeof probe, "%s/bin/python", env);
        if (emb_is_executable(probe)) {
            snprintf(emb_python, sizeof emb_python, "%s", probe);
            return 1;
        }
    }
    if (emb_find_on_path("python3", emb_python, sizeof emb_python)
        || emb_find_on_path("python", emb_python, sizeof emb_python))
        return 1;
    return 0;
}

static void emb_do_init(void)
{
    char want[16];
    snprintf(want, sizeof want, "%d.%d.", PY_MAJOR_VERSION, PY_MINOR_VERSION);
    if (strncmp(Py_GetVersion(), want, strlen(want)) != 0) {
        snprintf(emb_errbuf, sizeof emb_errbuf,
                 "this library was built for Python %d.%d but the process runs Python %.*s",
                 PY_MAJOR_VERSION, PY_MINOR_VERSION, (int)strcspn(Py_GetVersion(), " "),
                 Py_GetVersion());
        goto fail;
    }
    if (!Py_IsInitialized()) {
        PyConfig config;
        PyStatus status;
        int found = emb_find_python();
        if (found < 0)
            goto fail;
        PyConfig_InitPythonConfig(&config);
        config.install_signal_handlers = 0;
        config.parse_argv = 0;
        if (found) {
            status = PyConfig_SetBytesString(&config, &config.program_name, emb_python);
            if (PyStatus_Exception(status)) {
                PyConfig_Clear(&config);
                snprintf(emb_errbuf, sizeof emb_errbuf, "cannot set program name %s: %s",
                         emb_python, status.err_msg ? status.err_msg : "?");
                goto fail;
            }
        }
        status = Py_InitializeFromConfig(&config);
        PyConfig_Clear(&config);
        if (PyStatus_Exception(status)) {
            snprintf(emb_errbuf, sizeof emb_errbuf, "Py_InitializeFromConfig failed (%s): %s",
                     found ? emb_python : "default prefix",
                     status.err_msg ? status.err_msg : "unknown error");
            goto fail;
        }
        (void)PyEval_SaveThread(); /* release the GIL; every callback takes it back */
    }
    if (cffi_start_python() != 0) {
        snprintf(emb_errbuf, sizeof emb_errbuf,
                 "the embedded module's start-up code failed (traceback above) in the Python %s%s: "
                 "pymoorfem and cffi must be installed there (pip install pymoorfem), or set %s to an "
                 "interpreter that has them",
                 emb_python[0] ? "at " : "", emb_python[0] ? emb_python : "of this process", EMB_PYTHON_ENV);
        goto fail;
    }
    emb_status = 0;
    emb_errbuf[0] = '\0';
    return;
fail:
    emb_status = -1;
    fprintf(stderr, "%s: embedded Python failed to start: %s\n", EMB_PRODUCT, emb_errbuf);
    fflush(stderr);
}

/* 0 when Python is running and the embedded module is ready, -1 otherwise. */
static int emb_ensure(void)
{
    pthread_once(&emb_once, emb_do_init);
    return emb_status;
}
