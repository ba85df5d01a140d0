"""All numba options in one place. Every hot kernel is compiled with ``njit`` from here."""

from __future__ import annotations

import numba

#: serial kernels (cached on disk so a second run starts in milliseconds)
njit = numba.njit(cache=True, fastmath=False, nogil=True)

#: small per-particle helpers, inlined at numba IR level into the kernel that calls them. A
#: call that numba leaves in place costs an atomic reference-count increment and decrement
#: for every array it passes: for the sphc EOS's solid state, more than its arithmetic
njit_inline = numba.njit(cache=True, fastmath=False, nogil=True, inline="always")


def njit_parallel(func):
    """A kernel that runs its outer ``prange`` over particles on all cores (gather form:
    each particle writes only its own outputs, so no write races)."""
    return numba.njit(cache=True, fastmath=False, nogil=True, parallel=True)(func)


prange = numba.prange


# The run's dimension as a compile-time constant: a loop template that calls ``space_dim()``
# and has it bound by ``sphc_core.specialize`` to one of these sees a literal, so its loops
# over dimensions and components unroll (with a run-time dim bound the pair passes ran
# ~2x slower).
@njit
def _dim_1():
    return 1


@njit
def _dim_2():
    return 2


@njit
def _dim_3():
    return 3


#: ``specialize(template, space_dim=DIM_CONSTANTS[dim])``
DIM_CONSTANTS = {1: _dim_1, 2: _dim_2, 3: _dim_3}


#: below this many particles the parallel loops run on one thread: the fork-join cost of a
#: parallel region (tens of microseconds, milliseconds on a loaded machine) exceeds the work
SERIAL_BELOW = 4000


class threads_for:  # noqa: N801 - used as a context manager: ``with threads_for(n):``
    """Run the enclosed numba parallel loops on one thread for small problems."""

    def __init__(self, n_particles: int):
        self.serial = n_particles < SERIAL_BELOW

    def __enter__(self):
        if self.serial:
            self.previous = numba.get_num_threads()
            numba.set_num_threads(1)
        return self

    def __exit__(self, *exc):
        if self.serial:
            numba.set_num_threads(self.previous)
        return False
