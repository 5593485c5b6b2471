#pragma once
/// \file
/// The `nhat_*` keys of every controller on the inverse-dynamics inner loop
/// (control/inner_loop.hpp: τ = B(q) u + n̂), for any parameter struct P with a member
/// `InnerLoopParams inner_loop`: Ferrara 2015's PD, SSOSM, ISSOSM and the super-twisting laws.

#include <string>
#include <utility>
#include <vector>

#include "app/scenario/keys.hpp"
#include "robosmc/control/inner_loop.hpp"

namespace robosmc::app {

template <typename P>
std::vector<Key<P>> inner_loop_keys() {
  auto flag = [](std::string name, bool InnerLoopParams::*member, std::string rule) {
    return Key<P>{
        name, "", std::move(rule),
        [name, member](const YamlNode& node, P& p, Eigen::Index) {
          p.inner_loop.*member = node.boolean(name, p.inner_loop.*member);
        },
        [member](const P& p) { return std::string(p.inner_loop.*member ? "true" : "false"); }};
  };
  return {
      flag("nhat_coriolis_gravity", &InnerLoopParams::coriolis_gravity,
           "n_hat includes C(q, q') q' + g(q), eq. (33)"),
      flag("nhat_viscous_friction", &InnerLoopParams::viscous_friction, "n_hat includes F_v q'"),
      flag("nhat_static_friction", &InnerLoopParams::static_friction,
           "n_hat includes F_s sgn(q') (left out, as in the paper)"),
      Key<P>{"nhat_scale", "-", "finite, n_hat = nhat_scale x (the terms above)",
             [](const YamlNode& node, P& p, Eigen::Index) {
               p.inner_loop.scale = node.number("nhat_scale", p.inner_loop.scale);
             },
             [](const P& p) { return key_text(p.inner_loop.scale); }}};
}

/// `keys` followed by the inner-loop keys.
template <typename P>
std::vector<Key<P>> with_inner_loop(std::vector<Key<P>> keys) {
  for (auto& k : inner_loop_keys<P>()) keys.push_back(std::move(k));
  return keys;
}

}  // namespace robosmc::app
