// fixture for cmake/check_layers.cmake: a scenario file may not use the cli room
#include "app/cli/commands.hpp"
