// One controller link (a transport speaking a protocol) as the executive thread sees it:
// polled for input, told when a step is done and when the run ends (thesis sections 1.3 and 4.3.3).
#pragma once

#include <chrono>
#include <cstdint>
#include <string>

#include "cadmus/link/register_map.hpp"

namespace cadmus::link {

enum class PollResult { idle, step_requested };

// The status a link reports once the run is over (the UDP reply's status field).
inline constexpr int status_running = 0;
inline constexpr int status_finished = 1;  // the run ended normally
inline constexpr int status_stalled = 2;   // the run ended because the controller stopped

class Link {
 public:
  // What a link has seen since it was opened. Fields a transport has no use for stay 0.
  struct Counters {
    std::uint64_t bytes_in = 0;              // serial bytes, or UDP datagram bytes, received
    std::uint64_t bytes_out = 0;             // bytes handed to the kernel
    std::uint64_t garbage_bytes = 0;         // serial: not a command byte where one was due
    std::uint64_t truncated_writes = 0;      // serial: writes dropped after the inter-byte timeout
    std::uint64_t malformed_datagrams = 0;   // UDP: wrong size, magic, version, type or count
    std::uint64_t requests = 0;              // serial: read and write commands; UDP: datagrams
    std::uint64_t reads = 0;                 // register reads asked for
    std::uint64_t writes = 0;                // register writes received (accepted or not)
    std::uint64_t replies = 0;               // serial: read answers; UDP: reply datagrams sent
    std::uint64_t retries_answered = 0;      // UDP: repeated sequence answered from the last reply
    std::uint64_t steps_requested = 0;       // lockstep triggers
    std::uint64_t ignored_after_finish = 0;  // serial bytes dropped after finish()
    std::uint64_t output_stalls = 0;   // serial: input paused because replies could not go out
    std::uint64_t send_failures = 0;   // UDP replies or serial bytes the kernel refused
    std::uint64_t receive_errors = 0;  // reads or receives that failed other than "no data"
    std::uint64_t hangups = 0;         // serial: the line hung up (adapter unplugged, pty closed)
  };

  virtual ~Link();

  // Processes input for at most `timeout` (0: only what is already there). In lockstep it
  // returns step_requested as soon as a write completes the command set, leaving any further
  // input (and, for UDP, the reads and reply of the triggering request) for after the step;
  // until stepped() is called it keeps returning step_requested without reading anything.
  // Real-time safe in the implementations: no allocation, lock or exception.
  virtual PollResult poll(std::chrono::nanoseconds timeout) = 0;

  // Called after every step, in every timing mode, once the sensors are updated: finishes
  // what was held (UDP: takes the reads, sends the reply carrying step_index) and clears the
  // written flags. step_index is the number of steps simulated so far.
  virtual void stepped(std::uint64_t step_index) noexcept = 0;

  // The run ended with status_finished or status_stalled: UDP answers later requests with
  // that status and applies no more writes; serial discards further input.
  virtual void finish(int status) noexcept = 0;

  [[nodiscard]] virtual Counters counters() const noexcept = 0;

  // "serial /dev/pts/3 115200 8N1", "udp 127.0.0.1:5600".
  [[nodiscard]] virtual std::string describe() const = 0;

  // Protocol-specific counts for the run summary, one line ("" when counters() says it all).
  [[nodiscard]] virtual std::string counters_text() const { return {}; }

  // The local port a network link listens on (the ephemeral one when 0 was asked for);
  // 0 for a link without one.
  [[nodiscard]] virtual int port() const noexcept { return 0; }
};

// Throws cadmus::Error naming the link when lockstep is asked for but the register map has no
// command register: nothing could ever trigger a step.
void require_lockstep_trigger(const RegisterMap& registers, bool lockstep,
                              const std::string& link_name);

}  // namespace cadmus::link
