// Purpose: an in-order scan whose cheap "nothing to do" test runs ahead on helper threads:
// the loop of Algorithm 1 and the tour router's pool, which both ask of every edge in turn
// whether it adds coverage while coverage only grows.
#pragma once

#include <cstddef>
#include <functional>

namespace surecover {

// Calls visit(i) for i = 0 .. count - 1 in order, except for the i whose skip(i) was true
// when evaluated. visit must itself decide whether i is worth its work (everything skip
// asks, asked again): skip is only an earlier, cheaper "no" that helpers compute ahead. skip
// runs on `threads` - 1 helper threads (and on the calling thread when it would otherwise
// wait), in blocks a bounded distance ahead of visit; it must be safe to call concurrently
// with visit, and once true for some state it must stay true for every later state
// (coverage only grows: "adds nothing" stays true). With one thread skip is never called
// (it would only ask twice). Which i visit acts on, and in which order, does not depend on
// `threads`.
void scan_ahead(std::size_t count, const std::function<bool(std::size_t)>& skip,
                const std::function<void(std::size_t)>& visit, int threads);

}  // namespace surecover
