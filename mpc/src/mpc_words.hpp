#pragma once
// The words the configuration spells the MPC's enums with, one table each (enum_words.hpp): the
// mpc.* keys' words, readers and writers, and the *_name functions of controller.hpp read them.
// Each table lists its words in the order docs/config.md gives them.

#include <array>

#include "stride/mpc/controller.hpp"
#include "stride/problem/enum_words.hpp"

namespace stride::mpc {

using problem::EnumWord;

inline constexpr std::array<EnumWord<Shrinking>, 2> kShrinkingWords{{
    {Shrinking::kFewerIntervals, "fewer_intervals"},
    {Shrinking::kShorterIntervals, "shorter_intervals"},
}};
inline constexpr std::array<EnumWord<StepStart>, 2> kStepStartWords{{
    {StepStart::kShift, "shift"},
    {StepStart::kRollout, "rollout"},
}};
inline constexpr std::array<EnumWord<ReferenceGrid>, 2> kReferenceGridWords{{
    {ReferenceGrid::kTask, "task"},
    {ReferenceGrid::kController, "controller"},
}};
inline constexpr std::array<EnumWord<FinalCoordinates>, 2> kFinalCoordinatesWords{{
    {FinalCoordinates::kTravel, "travel"},
    {FinalCoordinates::kTask, "task"},
}};
inline constexpr std::array<EnumWord<StepLimit>, 2> kStepLimitWords{{
    {StepLimit::kTimeLimit, "time_limit"},
    {StepLimit::kDeadline, "deadline"},
}};
inline constexpr std::array<EnumWord<Delay>, 3> kDelayWords{{
    {Delay::kPeriod, "period"},
    {Delay::kMeasured, "measured"},
    {Delay::kNone, "none"},
}};

}  // namespace stride::mpc
