// What the compiler says about a plant, as the user should read it. The
// generated source carries #line directives, so a diagnostic about an equation
// already names plant.yaml:line:column; what is left to remove is the
// context the compiler adds about the generated code around it ("In member
// function 'void {anonymous}::Plant_::derivatives_(...)'", "In instantiation
// of ...", "In file included from ..."), which names nothing the user wrote.
#pragma once

#include <string>

namespace cadmus::plantdef {

// The compiler's output without those context lines; diagnostics, their
// notes and their source excerpts are kept as they are.
std::string user_diagnostics(const std::string& compiler_output);

}  // namespace cadmus::plantdef
