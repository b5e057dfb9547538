#pragma once
//! The statistics of a setting's members: count, mean, standard error of the mean (the sample
//! standard deviation over sqrt(n); NaN below 2 members), smallest and largest, over the members'
//! finite values; and which members jammed.
#include <cstddef>
#include <vector>

namespace granmix::study {

struct MemberStatistics {
  std::size_t count = 0;
  double mean, sem, min, max;  //!< NaN without a finite value (sem: below 2)
};

MemberStatistics member_statistics(const std::vector<double>& values);

//! Jammed members: P_B below half the median P_B of the setting's members (the rule of
//! perf/ensemble_bias.py: a jammed bar leaves the bed nearly still, its P_B far below the
//! others'). One flag per value; a non-finite P_B is not counted.
std::vector<bool> jammed_members(const std::vector<double>& p_b);

}  // namespace granmix::study
