#pragma once
// Shared by the link's end-to-end tests: bringing a controller (FramedBoard) and a board
// (BoardEndpoint) into one session inside one test process.
#include <chrono>
#include <future>

#include <gtest/gtest.h>

#include "link/board_endpoint.h"
#include "link/framed_board.h"

namespace blaberus::hardware::testing {

using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;

// Runs board.open(timeout) on another thread while this one serves the endpoint, so the
// Hello is answered; rethrows what open() threw.
inline void connect(FramedBoard& board, BoardEndpoint& endpoint, std::chrono::milliseconds timeout = 3000ms) {
  auto opened = std::async(std::launch::async, [&] { board.open(timeout); });
  BoardEndpoint::Command ignored;
  while (opened.wait_for(0ms) != std::future_status::ready) endpoint.poll(ignored, Clock::now() + 2ms);
  opened.get();
}

// Polls the endpoint until a command arrives or `wait` passes.
inline bool next_command(BoardEndpoint& endpoint, BoardEndpoint::Command& out, std::chrono::milliseconds wait = 1000ms) {
  return endpoint.poll(out, Clock::now() + wait);
}

// Every frame that arrived is counted once: as accepted or under one reason (wrong_peer
// datagrams are dropped before they count as arrived).
inline ::testing::AssertionResult every_frame_counted_once(const LinkCounters& c) {
  const std::uint64_t refused = c.dropped() - c.wrong_peer;
  if (c.received == c.accepted + refused) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "received " << c.received << " != accepted " << c.accepted << " + refused " << refused;
}

}  // namespace blaberus::hardware::testing
