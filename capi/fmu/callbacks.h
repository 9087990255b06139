/*
 * callbacks.h -- the boundary between the C FMI exports of a pymoorfem FMU and its Python side
 * (pymoorfem/abi/fmu.py).  Every function below is a cffi extern "Python" callback; pymoorfem.abi.fmu_build
 * reads this file both as the cffi cdef (inside extern "Python" { ... }) and, prefixed with
 * "static", as the forward declarations the C code needs.  One declaration per line.
 *
 * Every int result is an FMI status, numbered as in FMI 2 and FMI 3 alike:
 * 0 OK, 1 Warning, 2 Discard, 3 Error, 4 Fatal.  Value references are uint32_t in both versions
 * (fmi2ValueReference is unsigned int); FMI 2 Integer is int (32 bit here), FMI 3 Int32 int32_t.
 * Real get/set take nvalues as well as n: an FMI 3 array is one value reference with many values (FMI 2
 * passes n twice).  FMU states are 64-bit ids (never 0) cast to fmi2FMUstate / fmi3FMUState pointers.
 */
int _pmf_instantiate(pmf_instance *inst, const char *token, const char *resources);
void _pmf_free_instance(pmf_instance *inst);
int _pmf_set_debug_logging(pmf_instance *inst, int on, size_t n, const char *const *categories);
int _pmf_setup_experiment(pmf_instance *inst, int tolerance_defined, double tolerance, double start_time, int stop_defined, double stop_time);
int _pmf_enter_initialization_mode(pmf_instance *inst);
int _pmf_exit_initialization_mode(pmf_instance *inst);
int _pmf_terminate(pmf_instance *inst);
int _pmf_reset(pmf_instance *inst);
int _pmf_do_step(pmf_instance *inst, double t, double h);
int _pmf_get_real(pmf_instance *inst, const uint32_t *vr, size_t n, double *values, size_t nvalues);
int _pmf_set_real(pmf_instance *inst, const uint32_t *vr, size_t n, const double *values, size_t nvalues);
int _pmf_get_integer(pmf_instance *inst, const uint32_t *vr, size_t n, int32_t *values);
int _pmf_set_integer(pmf_instance *inst, const uint32_t *vr, size_t n, const int32_t *values);
int _pmf_get_string(pmf_instance *inst, const uint32_t *vr, size_t n, const char **values);
int _pmf_set_string(pmf_instance *inst, const uint32_t *vr, size_t n, const char *const *values);
int _pmf_no_variables(pmf_instance *inst, const char *function, const char *type, const uint32_t *vr, size_t n);
int _pmf_get_state(pmf_instance *inst, uint64_t *state);
int _pmf_set_state(pmf_instance *inst, uint64_t state);
int _pmf_free_state(pmf_instance *inst, uint64_t state);
int _pmf_state_size(pmf_instance *inst, uint64_t state, size_t *size);
int _pmf_serialize_state(pmf_instance *inst, uint64_t state, char *data, size_t size);
int _pmf_deserialize_state(pmf_instance *inst, const char *data, size_t size, uint64_t *state);
