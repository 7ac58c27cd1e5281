# ehsa::link: the documented binary frames between a rig and the PHM engine (frames.hpp) and
# the receive-side sequencer. Part of the onboard core: allocation-free, no exceptions.
target_sources(ehsa_core PRIVATE frames.cpp sequencer.cpp)
