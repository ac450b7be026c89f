#pragma once
// The declared comparisons of the studies REPORT.md tests beyond the report's own findings: each
// one-sided test of H1 "a > b" from a study's reference, a family of them decided by Holm's
// step-down procedure, and the table columns and prose the sections print them with.

#include <string>
#include <vector>

#include "engine/hypothesis.h"
#include "engine/io/reference_json.h"

namespace mrcov::cli {

// Every comparison of a family is one test of it, decided by Holm's step-down procedure at this
// level: the chance of any false "holds" in the family is at most 1%.
inline constexpr double kFamilyLevel = 0.01;

struct Tested {
  std::string study;
  const io::ReferenceComparison* comparison;
  std::string test;
  engine::PValue p;
  bool holds = false;
};

// The one-sided test of H1 "a > b" that fits the comparison, as the study's summary.md picks it.
void Test(const io::Reference& r, Tested& t);

// Holm: the k p-values ascending, the i-th (from 0) holds at level / (k - i) while every
// smaller one did.
void Decide(std::vector<Tested>& tests);

// A comparison's columns from its metric to its verdict, as every table of the sections prints
// them.
std::string Columns(const io::Reference& r, const Tested& t);

// The distinct values of `values`, in their first order, joined by ", ".
std::string Distinct(const std::vector<std::string>& values);

// `items` as prose: "a", "a and b", "a, b and c".
std::string Listed(const std::vector<std::string>& items);

// How many of `tests` hold.
size_t Holding(const std::vector<Tested>& tests);

}  // namespace mrcov::cli
