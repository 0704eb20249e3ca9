// Every friction model of thesis section 3.3 (eqs. 3.24-3.42) in one
// include: static laws, the Karnopp stick-slip pattern and the dynamic models.
#pragma once

#include "cadmus/model/friction/bristle.hpp"
#include "cadmus/model/friction/combined.hpp"
#include "cadmus/model/friction/coulomb.hpp"
#include "cadmus/model/friction/dahl.hpp"
#include "cadmus/model/friction/lugre.hpp"
#include "cadmus/model/friction/reset_integrator.hpp"
#include "cadmus/model/friction/stiction.hpp"
#include "cadmus/model/friction/viscous.hpp"
