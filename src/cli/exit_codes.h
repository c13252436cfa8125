// Purpose: the tool's exit statuses (README documents them).
#pragma once

namespace surecover::cli {

inline constexpr int kExitOk = 0;
inline constexpr int kExitFailure = 1;     // the work ran but failed (e.g. a batch job failed)
inline constexpr int kExitBadInput = 2;    // bad arguments, unreadable or invalid input
inline constexpr int kExitInternal = 3;    // an unexpected error inside surecover

}  // namespace surecover::cli
