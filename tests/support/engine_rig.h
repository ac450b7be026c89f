#pragma once
// Test support: a compiled model with its state at k = 0 and its scratch, for tests that set a
// state up by hand and run one stage on it.

#include <cstdint>

#include "engine/model.h"
#include "engine/state.h"

namespace mrcov::test {

struct EngineRig {
  engine::Model model;
  engine::State state;
  engine::Scratch scratch;
  explicit EngineRig(const engine::Scenario& s, engine::Algorithm a = engine::Algorithm::kModified,
                     uint64_t seed = 0)
      : model(engine::Compile(s, a)),
        state(engine::MakeState(model, seed)),
        scratch(engine::MakeScratch(model)) {}
};

}  // namespace mrcov::test
