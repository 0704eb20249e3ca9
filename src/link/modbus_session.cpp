// One Modbus request at a time: check it against the tables, apply its writes, hold it across
// the lockstep step it triggers, answer it through libmodbus (which frames the reply: the
// MBAP header with the request's transaction id, or the slave address and CRC).
#include "modbus_session.hpp"

#include <algorithm>
#include <span>

#include <fmt/core.h>

namespace cadmus::link::modbus {

Session::Session(Context ctx, RegisterMap& registers, WordOrder order, bool lockstep)
    : ctx_(std::move(ctx)),
      registers_(registers),
      tables_(registers, order),
      lockstep_(lockstep),
      header_(modbus_get_header_length(ctx_.get())) {
  rtu_ = header_ == 1;
  checksum_ = rtu_ ? 2 : 0;
  // libmodbus answers reads from this mapping: it points at the image take_reads fills.
  mapping_.nb_bits = register_count;
  mapping_.nb_input_bits = register_count;
  mapping_.nb_registers = register_count;
  mapping_.nb_input_registers = register_count;
  mapping_.tab_bits = image_.coils.data();
  mapping_.tab_input_bits = image_.discrete_inputs.data();
  mapping_.tab_registers = image_.holding.data();
  mapping_.tab_input_registers = image_.input.data();
}

// An RTU broadcast (slave address 0) is never answered (Modbus over serial line v1.02, 2.1).
bool Session::silent(const std::uint8_t* adu) const noexcept { return rtu_ && adu[0] == 0; }

bool Session::handle(const std::uint8_t* adu, int length, int socket) noexcept {
  common_.bytes_in += static_cast<std::uint64_t>(length);
  ++common_.requests;
  ++counters_.requests;
  if (silent(adu)) ++counters_.broadcasts;
  const std::span<const std::uint8_t> pdu(adu + header_,
                                          static_cast<std::size_t>(std::max(0, length - header_ - checksum_)));
  const Exception e = tables_.check(pdu, status_ != status_running, counters_);
  if (e != Exception::none) {
    refuse(adu, socket, e);
    return false;
  }
  common_.reads += static_cast<std::uint64_t>(Tables::read_quantity(pdu));
  if (Tables::writes(pdu[0])) {
    common_.writes += static_cast<std::uint64_t>(Tables::write_quantity(pdu));
    const bool any = tables_.apply_writes(pdu);
    if (lockstep_ && any && registers_.commands_complete()) {
      std::copy_n(adu, length, held_adu_.data());
      held_length_ = length;
      held_socket_ = socket;
      held_ = true;
      ++common_.steps_requested;
      return true;
    }
  }
  reply(adu, length, socket);
  return false;
}

void Session::reply(const std::uint8_t* adu, int length, int socket) noexcept {
  const std::span<const std::uint8_t> pdu(adu + header_, static_cast<std::size_t>(length - header_ - checksum_));
  tables_.take_reads(pdu, image_);  // the reads happen now, after any step
  if (silent(adu)) return;
  modbus_set_socket(ctx_.get(), socket);
  const int sent = modbus_reply(ctx_.get(), adu, length, &mapping_);
  if (sent > 0) {
    ++counters_.replies;
    ++common_.replies;
    common_.bytes_out += static_cast<std::uint64_t>(sent);
  } else {
    ++common_.send_failures;
  }
}

void Session::refuse(const std::uint8_t* adu, int socket, Exception code) noexcept {
  count_exception(code);
  if (silent(adu)) return;
  modbus_set_socket(ctx_.get(), socket);
  const int sent = modbus_reply_exception(ctx_.get(), adu, static_cast<unsigned>(code));
  if (sent > 0) {
    ++counters_.replies;
    ++common_.replies;
    common_.bytes_out += static_cast<std::uint64_t>(sent);
  } else {
    ++common_.send_failures;
  }
}

void Session::count_exception(Exception code) noexcept {
  switch (code) {
    case Exception::illegal_function: ++counters_.illegal_function; break;
    case Exception::illegal_address: ++counters_.illegal_address; break;
    case Exception::illegal_value: ++counters_.illegal_value; break;
    case Exception::device_failure: ++counters_.device_failure; break;
    case Exception::none: break;
  }
}

void Session::stepped() noexcept {
  registers_.clear_written();
  if (!held_) return;
  held_ = false;
  reply(held_adu_.data(), held_length_, held_socket_);
}

// The held write's step never happens: the master is told the run is over.
void Session::finish(int status) noexcept {
  status_ = status;
  if (!held_) return;
  held_ = false;
  refuse(held_adu_.data(), held_socket_, Exception::device_failure);
}

void Session::drop_held() noexcept {
  if (held_) ++common_.send_failures;
  held_ = false;
}

std::string Session::counters_text() const {
  const ModbusCounters& k = counters_;
  std::string text = fmt::format(
      "{} requests, {} replies; exceptions: {} illegal function, {} illegal address "
      "({} unmapped reads, {} refused writes), {} illegal value ({} oversized), "
      "{} device failure (writes after the end)",
      k.requests, k.replies, k.illegal_function, k.illegal_address, k.unmapped_reads,
      k.refused_writes, k.illegal_value, k.oversized_requests, k.device_failure);
  if (rtu_) {
    text += fmt::format("; dropped: {} bad CRC, {} malformed, {} for another unit; {} broadcasts",
                        k.bad_crc, k.malformed_frames, k.other_unit, k.broadcasts);
  } else {
    text += fmt::format("; {} malformed dropped; masters: {} connected, {} disconnected, {} refused",
                        k.malformed_frames, k.connections, k.disconnections, k.refused_connections);
  }
  return text;
}

}  // namespace cadmus::link::modbus
