/*
 * fmu_state.c -- FMU states, shared by fmi2.c and fmi3.c.
 *
 * #included after the declarations of the Python callbacks (callbacks.h).  A state is a 64-bit id of a
 * snapshot kept on the Python side, handed to the host cast to fmi2FMUstate / fmi3FMUState (both void *);
 * ids are never 0.  Each function checks its pointer arguments (Error with a message when NULL) and returns
 * the FMI status of the callback, 0 OK ... 4 Fatal.
 */

static int pmf_get_state(pmf_instance *I, const char *FN, void **state)
{
    uint64_t id;
    int st;
    if (!state)
        return pmf_null(I, FN, "the FMU state");
    id = (uint64_t)(uintptr_t)*state;
    st = _pmf_get_state(I, &id);
    if (st <= 1)
        *state = (void *)(uintptr_t)id;
    return st;
}

static int pmf_set_state(pmf_instance *I, const char *FN, void *state)
{
    if (!state)
        return pmf_null(I, FN, "the FMU state");
    return _pmf_set_state(I, (uint64_t)(uintptr_t)state);
}

static int pmf_free_state(pmf_instance *I, void **state)
{
    int st;
    if (!state || !*state)
        return 0;
    st = _pmf_free_state(I, (uint64_t)(uintptr_t)*state);
    if (st <= 1)
        *state = NULL;
    return st;
}

static int pmf_state_size(pmf_instance *I, const char *FN, void *state, size_t *size)
{
    if (!state)
        return pmf_null(I, FN, "the FMU state");
    if (!size)
        return pmf_null(I, FN, "size");
    return _pmf_state_size(I, (uint64_t)(uintptr_t)state, size);
}

static int pmf_serialize_state(pmf_instance *I, const char *FN, void *state, char *data, size_t size)
{
    if (!state)
        return pmf_null(I, FN, "the FMU state");
    if (!data)
        return pmf_null(I, FN, "serializedState");
    return _pmf_serialize_state(I, (uint64_t)(uintptr_t)state, data, size);
}

static int pmf_deserialize_state(pmf_instance *I, const char *FN, const char *data, size_t size, void **state)
{
    uint64_t id = 0;
    int st;
    if (!data)
        return pmf_null(I, FN, "serializedState");
    if (!state)
        return pmf_null(I, FN, "the FMU state");
    st = _pmf_deserialize_state(I, data, size, &id);
    if (st <= 1)
        *state = (void *)(uintptr_t)id;
    return st;
}
