// The raw peers of the lockstep link benchmark: the same bytes per cycle bounced between two
// threads over the same transport with plain socket and terminal calls, no protocol at all.
#pragma once

#include "link_bench.hpp"

namespace cadmus::bench {

// UDP on 127.0.0.1: one datagram of shape.udp_request_bytes() out, one of
// shape.udp_reply_bytes() back per cycle; blocking send and receive (2 s receive timeout).
Measurement raw_udp_pingpong(const CycleShape& shape, RunPlan plan);

// How the controller's side hands bytes to the pty: one write() per message and reads of
// whatever has come, or, as the firmware's Linux HAL does, one write() per byte and one
// poll() + read() per reply byte.
enum class ByteCalls { per_message, per_byte };

// A pty pair, raw on both ends: per cycle the round trips of shape.serial_rounds(). The
// simulator's side waits with poll() (2 s) and reads what is there, as the serial link does.
Measurement raw_pty_pingpong(const CycleShape& shape, RunPlan plan, ByteCalls calls);

}  // namespace cadmus::bench
