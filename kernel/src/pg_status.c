/* phaseguard: names of statuses and fault bits. */
#include "phaseguard/pg_status.h"

#include <stddef.h>

/* Names as arrays of characters in a struct (PG_NAME_SIZE covers the longest name and its NUL;
 * the tests compare every name): a name is then part of a global object, which the proofs see as
 * never NULL, while a table of pointers to literals would need the initializer of each entry. The
 * struct keeps the initializers in the brace form the MISRA check reads correctly (rules 9.2,
 * 9.4). */
#define PG_NAME_SIZE 32

typedef struct {
    char text[PG_NAME_SIZE];
} PgName;

static const PgName status_names[] = {
    {"PG_OK"},
    {"PG_ERR_NULL"},
    {"PG_ERR_CFG_KAPPA_IN"},
    {"PG_ERR_CFG_KAPPA_OUT"},
    {"PG_ERR_CFG_ORB_SOURCE"},
    {"PG_ERR_CFG_WINDOW_N"},
    {"PG_ERR_CFG_WINDOW_DELTA"},
    {"PG_ERR_CFG_ALPHA"},
    {"PG_ERR_CFG_R_IN"},
    {"PG_ERR_CFG_R_OUT"},
    {"PG_ERR_CFG_BETA"},
    {"PG_ERR_CFG_BETA_ZERO"},
    {"PG_ERR_CFG_FUSION"},
    {"PG_ERR_CFG_LAW"},
    {"PG_ERR_CFG_SSM"},
    {"PG_ERR_CFG_RSZ"},
    {"PG_ERR_CFG_MAX_AGE"},
    {"PG_ERR_CFG_UNCERTAINTY"},
    {"PG_ERR_CFG_OMEGA"},
    {"PG_ERR_CFG_DT"},
    {"PG_ERR_CFG_LIMITER"},
    {"PG_ERR_CFG_PHASE_MODE"},
    {"PG_ERR_COUNT"},
    {"PG_ERR_NONFINITE"},
    {"PG_ERR_RANGE"},
    {"PG_ERR_STALE"},
    {"PG_ERR_PHASE_STATE"},
    {"PG_ERR_PATH"},
};

/* the table must name every status, no more and no less */
typedef char pg_status_table_matches[((sizeof(status_names) / sizeof(status_names[0])) ==
                                      (size_t)PG_STATUS_COUNT) ? 1 : -1];

static const PgName fault_names[] = {
    {"PG_FAULT_COUNT"},       {"PG_FAULT_ROBOT_POS"}, {"PG_FAULT_ROBOT_VEL"}, {"PG_FAULT_WINDOW"},
    {"PG_FAULT_HUMAN_POS"},   {"PG_FAULT_HUMAN_RADIUS"}, {"PG_FAULT_HUMAN_AGE"}, {"PG_FAULT_HUMAN_VEL"},
    {"PG_FAULT_STALE"},       {"PG_FAULT_PHASE"},     {"PG_FAULT_CONFIG"},    {"PG_FAULT_NULL"},
};

/* one name per bit of PG_FAULT_ALL */
typedef char pg_fault_table_matches[((sizeof(fault_names) / sizeof(fault_names[0])) == 12u) &&
                                     (PG_FAULT_ALL == 0x0FFFu) ? 1 : -1];

const char* pg_status_str(PgStatus status)
{
    const char* name = "PG_STATUS_UNKNOWN";
    const int code = (int)status;
    if ((code >= 0) && (code < (int)PG_STATUS_COUNT)) {
        name = &status_names[code].text[0];
    }
    return name;
}

const char* pg_fault_str(uint32_t fault_bit)
{
    const char* name = "PG_FAULT_UNKNOWN";
    uint32_t i;
    uint32_t bit = 1u;
    if (fault_bit == 0u) {
        name = "PG_FAULT_NONE";
    }
    /* exactly one known bit: find its position (bit is 1 << i) */
    /*@ loop invariant idx: 0 <= i <= 12;
        loop invariant bit: (i == 0 && bit == 1) || (i == 1 && bit == 2) || (i == 2 && bit == 4) ||
          (i == 3 && bit == 8) || (i == 4 && bit == 16) || (i == 5 && bit == 32) ||
          (i == 6 && bit == 64) || (i == 7 && bit == 128) || (i == 8 && bit == 256) ||
          (i == 9 && bit == 512) || (i == 10 && bit == 1024) || (i == 11 && bit == 2048) ||
          (i == 12 && bit == 4096);
        loop invariant named: name != \null;
        loop assigns i, bit, name;
        loop variant 12 - i;
     */
    for (i = 0u; i < 12u; ++i) {
        if (fault_bit == bit) {
            name = &fault_names[i].text[0];
        }
        bit = bit * 2u;
    }
    return name;
}
