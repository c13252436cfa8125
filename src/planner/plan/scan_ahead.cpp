// Purpose: blocks of skip tests computed ahead by helper threads while the loop goes on.
#include "planner/plan/scan_ahead.h"

#include <algorithm>
#include <atomic>
#include <cstdint>
#include <memory>
#include <thread>
#include <vector>

namespace surecover {
namespace {

// Items per look-ahead block, and how many blocks helpers may run ahead of the loop: far
// enough to keep them busy, near enough that few answers go stale. Small blocks let the
// loop compute blocks ahead itself instead of waiting for a helper's.
constexpr std::size_t kBlock = 64;
constexpr std::size_t kLead = 24;

}  // namespace

void scan_ahead(std::size_t count, const std::function<bool(std::size_t)>& skip,
                const std::function<void(std::size_t)>& visit, int threads) {
  // Alone, asking ahead only asks twice: visit decides at each turn anyway.
  if (threads <= 1) {
    for (std::size_t i = 0; i < count; ++i) visit(i);
    return;
  }
  const std::size_t blocks = (count + kBlock - 1) / kBlock;
  std::vector<std::uint8_t> skipped(count, 0);
  const auto ready = std::make_unique<std::atomic<bool>[]>(blocks);
  std::atomic<std::size_t> next_block{0};  // next block whose answers nobody computes yet
  std::atomic<std::size_t> current{0};     // block the loop is on
  const auto look_ahead = [&](std::size_t b) {
    for (std::size_t i = b * kBlock; i < std::min(count, (b + 1) * kBlock); ++i) skipped[i] = skip(i) ? 1 : 0;
    ready[b].store(true, std::memory_order_release);
    ready[b].notify_all();
  };
  const auto helper = [&] {
    for (std::size_t b = next_block++; b < blocks; b = next_block++) {
      for (std::size_t c = current.load(); b > c + kLead; c = current.load()) current.wait(c);
      look_ahead(b);
    }
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < std::max(1, threads); ++t) pool.emplace_back(helper);
  for (std::size_t b = 0; b < blocks; ++b) {
    // Until this block's answers are in, compute the next untaken block's here (this one's
    // when no helper has taken it, or when there is no helper).
    while (!ready[b].load(std::memory_order_acquire)) {
      const std::size_t c = next_block.load() <= b + kLead ? next_block++ : blocks;
      if (c < blocks) look_ahead(c);
      else ready[b].wait(false, std::memory_order_acquire);
    }
    for (std::size_t i = b * kBlock; i < std::min(count, (b + 1) * kBlock); ++i)
      if (!skipped[i]) visit(i);
    current.store(b + 1);
    current.notify_all();
  }
  for (auto& t : pool) t.join();
}

}  // namespace surecover
