// Compiles every core/ header under the core's flags (-fno-exceptions -fno-rtti, EIGEN_NO_MALLOC)
// and instantiates the templates with the capacities used onboard, so a header that needs
// exceptions or RTTI fails the library build, not a user's.
#include "ehsa/core/ring_buffer.hpp"
#include "ehsa/core/rng.hpp"
#include "ehsa/core/sensor_frame.hpp"
#include "ehsa/core/status.hpp"

namespace ehsa::core {
template class RingBuffer<double, 16>;
}  // namespace ehsa::core
