// FaultChain for the engine's model (GrowthModel); the definitions are in fault_chain_impl.hpp.
#include "ehsa/engine/fault_chain_impl.hpp"

namespace ehsa::engine {

template class FaultChain<prognosis::GrowthModel>;

}  // namespace ehsa::engine
