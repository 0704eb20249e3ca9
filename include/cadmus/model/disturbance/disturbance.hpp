// Every disturbance source and the cutting-force model in one include (thesis
// eqs. 6.15-6.18 and section 6.3.1).
#pragma once

#include "cadmus/model/disturbance/csv_column.hpp"
#include "cadmus/model/disturbance/cutting_force.hpp"
#include "cadmus/model/disturbance/cutting_force_record.hpp"
#include "cadmus/model/disturbance/disturbance_source.hpp"
#include "cadmus/model/disturbance/feed_direction.hpp"
#include "cadmus/model/disturbance/float32_file.hpp"
#include "cadmus/model/disturbance/function_source.hpp"
#include "cadmus/model/disturbance/pulse_train.hpp"
#include "cadmus/model/disturbance/random_source.hpp"
#include "cadmus/model/disturbance/recorded_source.hpp"
