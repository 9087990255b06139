/*
 * pymoorfem -- MoorDyn-compatible C API: shared definitions.
 *
 * Return codes, log levels and the macros used by every other header
 * (MoorDyn2.h, MoorDyn.h, Line.h, Point.h, Body.h, Rod.h, Waves.h, Seafloor.h)
 * and offered to hosts: DECLDIR, PARAM_UNUSED, DEPRECATED, __FUNC_NAME__,
 * __PRETTY_FUNC_NAME__, XSTR, STR.  Version macros are in Config.h.
 * The names and values are those of MoorDyn v2 so that hosts written against
 * MoorDyn compile and link against libmoordyn.so.2 from pymoorfem unchanged.
 */
#ifndef __MOORDYNAPI_H__
#define __MOORDYNAPI_H__

/* DECLDIR: export/import decoration.  Empty for hosts on Linux/macOS. */
#ifdef MoorDyn_EXPORTS
#  ifdef WIN32
#    define DECLDIR __declspec(dllexport)
#  elif defined(__GNUC__) && __GNUC__ >= 4
#    define DECLDIR __attribute__((visibility("default")))
#  else
#    define DECLDIR
#  endif
#else
#  ifdef WIN32
#    define DECLDIR __declspec(dllimport)
#  else
#    define DECLDIR
#  endif
#endif

/* PARAM_UNUSED: marks an unused function parameter. */
#if defined(__GNUC__) && ((__GNUC__ > 2) || (__GNUC__ == 2 && __GNUC_MINOR__ > 6))
#  define PARAM_UNUSED __attribute__((__unused__))
#else
#  define PARAM_UNUSED
#endif

/* DEPRECATED: marks functions kept only for backward compatibility. */
#ifdef _MSC_VER
#  define DEPRECATED __declspec(deprecated)
#elif defined(__GNUC__) || defined(__clang__)
#  define DEPRECATED __attribute__((__deprecated__))
#else
#  define DEPRECATED
#endif

/* __FUNC_NAME__: the name of the enclosing function, as a string. */
#ifndef __FUNC_NAME__
#  ifdef _MSC_VER
#    define __FUNC_NAME__ __FUNCTION__
#  else
#    define __FUNC_NAME__ __func__
#  endif
#endif

/* __PRETTY_FUNC_NAME__: the full signature of the enclosing function, as a
 * string (the compiler's decorated name: C++ scope and argument types).  C has
 * no decorated names: there it is the plain name, as GCC's __PRETTY_FUNCTION__
 * is in C (spelled __func__ here so that -pedantic C stays quiet). */
#ifndef __PRETTY_FUNC_NAME__
#  ifdef _MSC_VER
#    define __PRETTY_FUNC_NAME__ __FUNCSIG__
#  elif defined(__cplusplus) && (defined(__GNUC__) || defined(__clang__))
#    define __PRETTY_FUNC_NAME__ __PRETTY_FUNCTION__
#  else
#    define __PRETTY_FUNC_NAME__ __func__
#  endif
#endif

/* XSTR(x): x macro-expanded, then made a string; STR(x): x as written. */
#ifndef XSTR
#  define XSTR(s) STR(s)
#endif
#ifndef STR
#  define STR(s) #s
#endif

/* Log levels (MoorDyn_SetVerbosity, MoorDyn_SetLogLevel, MoorDyn_Log) */
#define MOORDYN_ERR_LEVEL 3      /* errors only */
#define MOORDYN_WRN_LEVEL 2      /* errors and warnings */
#define MOORDYN_MSG_LEVEL 1      /* plus informative messages */
#define MOORDYN_DBG_LEVEL 0      /* everything */
#define MOORDYN_NO_OUTPUT 4096   /* nothing at all */

/* Return codes of every int-valued function of the C API */
#define MOORDYN_SUCCESS 0               /* the call did what was asked */
#define MOORDYN_INVALID_INPUT_FILE -1   /* input file missing or unreadable */
#define MOORDYN_INVALID_OUTPUT_FILE -2  /* output file cannot be written */
#define MOORDYN_INVALID_INPUT -3        /* bad content in the input file */
#define MOORDYN_NAN_ERROR -4            /* a NaN appeared in the state or forces */
#define MOORDYN_MEM_ERROR -5            /* allocation failure / no instance (v1 API) */
#define MOORDYN_INVALID_VALUE -6        /* NULL or bad handle, index or argument */
#define MOORDYN_NON_IMPLEMENTED -7      /* feature not available in this model */
#define MOORDYN_UNHANDLED_ERROR -255    /* anything else (incl. embedded Python failure) */

#endif /* __MOORDYNAPI_H__ */
