// What a checkpoint/restart relies on: advancing in pieces equals advancing at once, and a
// simulation rebuilt from the host state plus exported pair history continues bit for bit.
#include "backend.hpp"
#include "helpers.hpp"

#include <gtest/gtest.h>

using namespace granmix;
using namespace granmix::test;

namespace {
EngineConfig stirred_config() { return small_stirred_box(); }
HostParticles stirred_bed(const EngineConfig& c) { return small_stirred_bed(c, 8, 25000); }
}  // namespace

TEST(Restart, AdvancingInPiecesIsBitwiseEqual) {
  on_backend([](auto space) {
    using Space = decltype(space);
    const EngineConfig c = stirred_config();
    const HostParticles bed = stirred_bed(c);
    Simulation<Space> whole(c, bed), pieces(c, bed);
    whole.set_bar_moving(true);
    pieces.set_bar_moving(true);
    whole.advance(1500);
    for (int n : {1, 299, 700, 500}) pieces.advance(n);
    EXPECT_TRUE(flatten(whole.host_state()) == flatten(pieces.host_state()));
  });
}

TEST(Restart, ResumeFromStateAndHistoryIsBitwiseEqual) {
  on_backend([](auto space) {
    using Space = decltype(space);
    const EngineConfig c = stirred_config();
    const HostParticles bed = stirred_bed(c);
    Simulation<Space> reference(c, bed);
    reference.set_bar_moving(true);
    reference.advance(800);

    // "Checkpoint": the host state (all Gear derivatives, wall history), the pair history,
    // the step count and the bar's motion flag.
    const HostParticles saved = reference.host_state();
    const PairHistory history = reference.export_history();
    ASSERT_GT(history.owner.size(), 25u);  // contacts with history
    Simulation<Space> resumed(c, saved, StartMode::resume);
    resumed.import_history(history);
    resumed.reset_clock(reference.step_count());
    resumed.set_bar_moving(true);

    reference.advance(1200);
    resumed.advance(1200);
    EXPECT_TRUE(flatten(reference.host_state()) == flatten(resumed.host_state()));

    // Without the history (or with a fresh start) the runs part: the check has teeth.
    Simulation<Space> forgetful(c, saved, StartMode::resume);
    forgetful.reset_clock(800);
    forgetful.set_bar_moving(true);
    forgetful.advance(1200);
    EXPECT_FALSE(flatten(reference.host_state()) == flatten(forgetful.host_state()));
  });
}
