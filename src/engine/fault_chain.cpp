// FaultChain for the engines' models (GrowthModel, ShapeGrowthModel, ClogGrowthModel); the definitions are in fault_chain_impl.hpp.
#include "ehsa/engine/fault_chain_impl.hpp"

namespace ehsa::engine {

template class FaultChain<prognosis::GrowthModel>;
template class FaultChain<prognosis::ShapeGrowthModel>;
template class FaultChain<prognosis::ClogGrowthModel>;

}  // namespace ehsa::engine
