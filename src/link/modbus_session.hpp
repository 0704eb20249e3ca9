// What the Modbus TCP server and RTU slave share: a libmodbus context for framing, the tables
// over the register map, the lockstep hold of the triggering write, and the counters.
#pragma once

#include <modbus/modbus.h>

#include <array>
#include <cstdint>
#include <memory>
#include <string>

#include "cadmus/link/link.hpp"
#include "cadmus/link/modbus_link.hpp"
#include "modbus_tables.hpp"

namespace cadmus::link::modbus {

struct ContextDeleter {
  void operator()(modbus_t* ctx) const noexcept { modbus_free(ctx); }
};
using Context = std::unique_ptr<modbus_t, ContextDeleter>;

class Session {
 public:
  // `ctx` frames requests for the transport; the caller sets its socket before each call.
  Session(Context ctx, RegisterMap& registers, WordOrder order, bool lockstep);

  // One complete request (the ADU as modbus_receive returned it) on `socket`: checked,
  // applied and answered, or, when it completes the command set in lockstep, held and
  // answered by stepped(). True when held.
  bool handle(const std::uint8_t* adu, int length, int socket) noexcept;
  // An exception reply to a request whose header was read but which cannot be served whole.
  void refuse(const std::uint8_t* adu, int socket, Exception code) noexcept;

  void stepped() noexcept;
  void finish(int status) noexcept;
  [[nodiscard]] bool held() const noexcept { return held_; }
  [[nodiscard]] int held_socket() const noexcept { return held_ ? held_socket_ : -1; }
  // The held request's socket is gone (its master disconnected): its reply is dropped.
  void drop_held() noexcept;

  [[nodiscard]] modbus_t* ctx() const noexcept { return ctx_.get(); }
  [[nodiscard]] int header_length() const noexcept { return header_; }
  ModbusCounters& counters() noexcept { return counters_; }
  [[nodiscard]] const ModbusCounters& counters() const noexcept { return counters_; }
  Link::Counters& common() noexcept { return common_; }
  [[nodiscard]] const Link::Counters& common() const noexcept { return common_; }
  [[nodiscard]] std::string counters_text() const;

 private:
  void reply(const std::uint8_t* adu, int length, int socket) noexcept;
  void count_exception(Exception code) noexcept;
  [[nodiscard]] bool silent(const std::uint8_t* adu) const noexcept;

  Context ctx_;
  RegisterMap& registers_;
  Tables tables_;
  TableImage image_;
  modbus_mapping_t mapping_{};
  bool lockstep_;
  bool rtu_;
  int header_;    // bytes before the function code: 7 (MBAP) or 1 (slave address)
  int checksum_;  // bytes after the PDU: 0 or 2 (CRC)
  std::array<std::uint8_t, MODBUS_MAX_ADU_LENGTH> held_adu_{};
  int held_length_ = 0;
  int held_socket_ = -1;
  bool held_ = false;
  int status_ = status_running;
  ModbusCounters counters_;
  Link::Counters common_;
};

}  // namespace cadmus::link::modbus
