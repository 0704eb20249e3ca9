// The Link interface's out-of-line destructor, which anchors its vtable in the library, and
// the checks every link makes when it opens.
#include "cadmus/link/link.hpp"

#include "cadmus/error.hpp"

namespace cadmus::link {

Link::~Link() = default;

void require_lockstep_trigger(const RegisterMap& registers, bool lockstep,
                              const std::string& link_name) {
  if (lockstep && registers.command_register_count() == 0)
    throw Error(ErrorCode::invalid_argument,
                link_name + ": lockstep needs at least one command register in the register map");
}

}  // namespace cadmus::link
