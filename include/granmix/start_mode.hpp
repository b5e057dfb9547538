#pragma once
//! How a Simulation starts from a given particle state: fresh, or resuming a checkpointed run.
namespace granmix {

//! How the constructor treats the Gear derivatives of the initial state.
enum class StartMode {
  fresh,   //!< accelerations from the forces of the initial state (higher derivatives as given)
  resume,  //!< every derivative as given: continuing a checkpointed run, bit for bit
};

}  // namespace granmix
