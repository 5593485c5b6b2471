#include "app/papers/registry.hpp"

#include "app/papers/ferrara2015/ferrara2015.hpp"
#include "app/papers/galicki2015/galicki2015.hpp"
#include "app/papers/wang2020/wang2020.hpp"

namespace robosmc::app {

const Registry& registry() {
  static const Registry all = [] {
    Registry r = Registry::builtin();
    register_wang2020(r);
    register_galicki2015(r);
    register_ferrara2015(r);
    return r;
  }();
  return all;
}

}  // namespace robosmc::app
