// fixture for cmake/check_layers.cmake: core may not use sim
#include "robosmc/sim/simulator.hpp"
