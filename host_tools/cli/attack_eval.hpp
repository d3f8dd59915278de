// rvplayer eval attacks [--suite DIR] --quad-model FILE --rover-model FILE: flies and diagnoses
// every case of the attack suite, scores the verdicts against the scenarios' ground truth and
// prints Table VIII rows per kind. Host only; args[0] is "attacks". Throws UsageError.
#pragma once
#include <string>
#include <vector>

namespace rvp::cli {

int run_attack_eval(const std::vector<std::string>& args);

}  // namespace rvp::cli
