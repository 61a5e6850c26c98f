// The one list of blunt's material laws, as types. Everything that must name every law follows
// from these lists: the variant a material holds (AnyLaw), the per-element states of a block
// (model/data/state.hpp), and which laws the batch element kernel runs, with its entry points for
// every instruction set (model/solver/element_batch.hpp). A new law is its header and a line
// here; a law with a case-file name also gets its row in the catalogue (law_registry.cpp), and
// one with a lane-wise update its *_lanes.hpp, included by model/solver/batch_kernel.hpp.
#pragma once

#include "model/materials/blatz_ko_foam.hpp"
#include "model/materials/damage.hpp"
#include "model/materials/elastic.hpp"
#include "model/materials/mooney_rivlin.hpp"
#include "model/materials/ogden.hpp"
#include "model/materials/plastic_kinematic.hpp"
#include "model/materials/viscoelastic.hpp"

#include <cstddef>
#include <type_traits>
#include <variant>

namespace blunt {

template <class... Laws> struct LawList {
  static constexpr std::size_t size = sizeof...(Laws);
  template <class Law> static constexpr bool contains = (std::is_same_v<Law, Laws> || ...);
};

namespace law_list_detail {
template <class... Lists> struct Concat;
template <class... A> struct Concat<LawList<A...>> { using type = LawList<A...>; };
template <class... A, class... B, class... Rest>
struct Concat<LawList<A...>, LawList<B...>, Rest...> {
  using type = typename Concat<LawList<A..., B...>, Rest...>::type;
};
template <template <class> class Wrap, class List> struct WrapEach;
template <template <class> class Wrap, class... Laws> struct WrapEach<Wrap, LawList<Laws...>> {
  using type = LawList<Wrap<Laws>...>;
};
template <class List> struct VariantOf;
template <class... Laws> struct VariantOf<LawList<Laws...>> { using type = std::variant<Laws...>; };
} // namespace law_list_detail

template <class... Lists> using ConcatLaws = typename law_list_detail::Concat<Lists...>::type;
template <template <class> class Wrap, class List>
using WrapEachLaw = typename law_list_detail::WrapEach<Wrap, List>::type;
template <class List> using VariantOfLaws = typename law_list_detail::VariantOf<List>::type;

// The hyperelastic laws: Prony terms (Viscoelastic<>) and damage (Damage<>) compose over each.
using HyperelasticLaws = LawList<ElasticLaw, MooneyRivlinLaw, OgdenLaw>;
// The laws that compose with nothing.
using PlainLaws = LawList<PlasticKinematicLaw, BlatzKoFoamLaw>;

using ViscoelasticLaws = WrapEachLaw<Viscoelastic, HyperelasticLaws>;

// Every law value a material can hold: the hyperelastic laws, each with Prony terms, the plain
// laws, then each hyperelastic law (with or without Prony terms) under damage.
using AllLaws =
    ConcatLaws<HyperelasticLaws, ViscoelasticLaws, PlainLaws, WrapEachLaw<Damage, HyperelasticLaws>,
               WrapEachLaw<Damage, ViscoelasticLaws>>;
using AnyLaw = VariantOfLaws<AllLaws>;

// The laws with a lane-wise update (model/materials/*_lanes.hpp), which the batch element kernel
// runs; the others take the scalar kernel.
using LaneLaws = LawList<MooneyRivlinLaw, ElasticLaw, Viscoelastic<MooneyRivlinLaw>,
                         Viscoelastic<ElasticLaw>, PlasticKinematicLaw>;

// Four alternatives per hyperelastic law (plain, with Prony terms, each under damage) and one per
// plain law: the generation, checked without naming any law.
static_assert(std::variant_size_v<AnyLaw> == 4 * HyperelasticLaws::size + PlainLaws::size);

} // namespace blunt
