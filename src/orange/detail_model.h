// orange (internal, libtorch): what a Model holds.
#pragma once

#include "orange/detail_networks.h"
#include "orange/model.h"

namespace orangesim::orange {

struct Model::Impl {
  std::shared_ptr<internal::NetworkImpl> network;
};

}  // namespace orangesim::orange
