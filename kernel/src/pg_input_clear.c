/* phaseguard: clearing an input before filling it. */
#include "phaseguard/pg_step.h"

#include <stddef.h>

void pg_input_clear(PgInput* in)
{
    static const PgInput zero = {0u};
    if (in != NULL) {
        *in = zero;
        /* the copy zeroed these already: restated so that the proof of the contract reads them
         * from the last stores, not through the copy of the whole structure */
        in->n_robot = 0u;
        in->n_window_points = 0u;
        in->n_human = 0u;
        in->phase.phi = 0.0;
        in->phase.omega = 0.0;
        in->phase.omega_rate = 0.0;
    }
}
