#include "app/papers/catalog.hpp"

#include "app/papers/ferrara2015/ferrara2015.hpp"
#include "app/papers/galicki2015/galicki2015.hpp"
#include "app/papers/wang2020/wang2020.hpp"

// registry() alone (not in catalog.cpp with the reproductions): the fuzz targets link it with the
// scenario room and the papers' registrations, without the rest of the app (fuzz/CMakeLists.txt)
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
