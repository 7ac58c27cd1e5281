// Compiles the header-only parts of ehsa::signal under the core's flags (-fno-exceptions
// -fno-rtti, EIGEN_NO_MALLOC) and instantiates the templates with capacities used onboard.
#include "ehsa/signal/derivative.hpp"
#include "ehsa/signal/low_pass.hpp"
#include "ehsa/signal/running_stats.hpp"
