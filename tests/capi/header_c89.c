/* The C API's header compiles as strict C89 (-std=c89 -pedantic -Werror): a compile check only. */
#include "robosmc/c/robosmc.h"

int robosmc_header_is_c89(void) {
  return ROBOSMC_OK + ROBOSMC_STATUS_OK;
}
