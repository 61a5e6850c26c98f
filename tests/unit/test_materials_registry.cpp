// The law registry: names, parameter declarations, range checks and the factory, including every
// material of the two seed studies (shared/data/validation/materials_seed_tables.md, in SI).
#include "model/materials/law_registry.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <gtest/gtest.h>
#include <optional>
#include <set>
#include <string>
#include <tuple>
#include <type_traits>
#include <vector>

namespace blunt {
namespace {

constexpr real MPa = 1e6, GPa = 1e9;

const ParamSpec* spec_in(std::span<const ParamSpec> specs, std::string_view name) {
  for (const ParamSpec& s : specs)
    if (s.name == name) return &s;
  return nullptr;
}

// Every value is declared by the law and inside its range, then the factory accepts it.
AnyLaw build(std::string_view law, real density, const ParamValues& v,
             std::vector<PronyTerm> prony = {}) {
  const LawDescription* d = find_law(law);
  EXPECT_NE(d, nullptr) << law;
  if (d)
    for (const auto& [key, value] : v) {
      const ParamSpec* s = spec_in(d->params, key);
      EXPECT_NE(s, nullptr) << law << " lacks " << key;
      if (s) {
        EXPECT_EQ(range_violation(*s, value), "") << law << "." << key;
      }
    }
  return make_law(law, density, v, prony);
}

void expect_failure_value(std::string_view key, real value) {
  const ParamSpec* s = spec_in(failure_param_specs(), key);
  ASSERT_NE(s, nullptr) << key;
  EXPECT_EQ(range_violation(*s, value), "");
}

TEST(MaterialsRegistry, EveryLawNameIsFoundUnknownIsNot) {
  for (std::string_view n :
       {"blatz_ko_foam", "elastic", "mooney_rivlin", "ogden", "plastic_kinematic", "rigid"}) {
    const LawDescription* d = find_law(n);
    ASSERT_NE(d, nullptr) << n;
    EXPECT_EQ(d->name, n);
    EXPECT_FALSE(d->summary.empty());
    EXPECT_FALSE(d->source.empty());
  }
  EXPECT_EQ(law_catalogue().size(), 6u);
  EXPECT_EQ(find_law("no_such_law"), nullptr);
  EXPECT_EQ(find_law("Elastic"), nullptr);
  EXPECT_EQ(find_law(""), nullptr);
  EXPECT_TRUE(find_law("rigid")->params.empty()); // rigid: only density
}

TEST(MaterialsRegistry, SpecsAreWellFormed) {
  std::vector<std::span<const ParamSpec>> lists{prony_param_specs(), failure_param_specs()};
  for (const LawDescription& d : law_catalogue())
    lists.push_back(d.params);
  for (const auto& list : lists) {
    std::set<std::string_view> names;
    for (const ParamSpec& s : list) {
      EXPECT_TRUE(names.insert(s.name).second) << "duplicate " << s.name;
      EXPECT_FALSE(s.description.empty()) << s.name;
      EXPECT_NE(s.name, "density"); // a common key handled by the parser
      if (s.default_value) {
        EXPECT_EQ(range_violation(s, *s.default_value), "") << s.name;
      }
    }
  }
  const auto* pk = find_law("plastic_kinematic");
  EXPECT_EQ(spec_in(pk->params, "E")->dimension, dim::pressure);
  EXPECT_EQ(spec_in(pk->params, "sigma_y")->dimension, dim::pressure);
  EXPECT_EQ(spec_in(pk->params, "nu")->dimension, dim::none);
  EXPECT_EQ(spec_in(pk->params, "C")->dimension, dim::rate);
  EXPECT_FALSE(spec_in(pk->params, "E")->default_value.has_value());
  EXPECT_EQ(spec_in(pk->params, "beta")->default_value, 0.0);
  EXPECT_EQ(spec_in(pk->params, "C")->default_value, 0.0);
  EXPECT_EQ(spec_in(pk->params, "P")->default_value, 1.0);
  const auto* mr = find_law("mooney_rivlin");
  for (const char* c : {"C20", "C02", "C11"})
    EXPECT_EQ(spec_in(mr->params, c)->default_value, 0.0);
  EXPECT_EQ(spec_in(mr->params, "C10")->dimension, dim::pressure);
  const auto* og = find_law("ogden");
  EXPECT_TRUE(og->accepts_prony);
  EXPECT_FALSE(spec_in(og->params, "nu")->default_value.has_value());
  EXPECT_FALSE(spec_in(og->params, "mu1")->default_value.has_value());
  for (const char* m : {"mu1", "mu2", "mu3"})
    EXPECT_EQ(spec_in(og->params, m)->dimension, dim::pressure) << m;
  for (const char* m : {"mu2", "mu3"})
    EXPECT_EQ(spec_in(og->params, m)->default_value, 0.0) << m;
  for (const char* a : {"alpha1", "alpha2", "alpha3"}) {
    EXPECT_EQ(spec_in(og->params, a)->dimension, dim::none) << a;
    EXPECT_EQ(spec_in(og->params, a)->default_value, 2.0) << a;
  }
  EXPECT_EQ(range_text(*spec_in(og->params, "nu")), "[0, 0.5)");
  EXPECT_EQ(prony_param_specs().size(), 18u);
  for (int i = 1; i <= 6; ++i) {
    const std::string n = std::to_string(i);
    EXPECT_EQ(spec_in(prony_param_specs(), "G" + n)->dimension, dim::pressure);
    EXPECT_EQ(spec_in(prony_param_specs(), "beta" + n)->dimension, dim::rate);
    EXPECT_EQ(spec_in(prony_param_specs(), "G" + n)->default_value, 0.0);
    EXPECT_EQ(spec_in(prony_param_specs(), "yield" + n)->dimension, dim::pressure);
    EXPECT_EQ(spec_in(prony_param_specs(), "yield" + n)->default_value, 0.0); // no slider
  }
  EXPECT_EQ(spec_in(failure_param_specs(), "plastic_strain")->dimension, dim::none);
  EXPECT_EQ(spec_in(failure_param_specs(), "max_principal_strain")->dimension, dim::none);
}

TEST(MaterialsRegistry, RangeTextAndViolations) {
  const auto* el = find_law("elastic");
  const ParamSpec& nu = *spec_in(el->params, "nu");
  const ParamSpec& E = *spec_in(el->params, "E");
  EXPECT_EQ(range_text(nu), "(-1, 0.5)");
  EXPECT_EQ(range_text(E), "(0, inf)");
  EXPECT_EQ(range_text(*spec_in(find_law("plastic_kinematic")->params, "beta")), "[0, 1]");
  EXPECT_EQ(range_text(*spec_in(prony_param_specs(), "G1")), "[0, inf)");
  EXPECT_EQ(range_text(*spec_in(find_law("mooney_rivlin")->params, "C11")), "(-inf, inf)");
  EXPECT_EQ(range_violation(nu, 0.4999), "");
  EXPECT_NE(range_violation(nu, 0.5).find("less than 0.5"), std::string::npos)
      << range_violation(nu, 0.5);
  EXPECT_NE(range_violation(nu, -1).find("greater than -1"), std::string::npos);
  EXPECT_NE(range_violation(E, 0).find("E = 0"), std::string::npos) << range_violation(E, 0);
  EXPECT_NE(range_violation(E, -5e6), "");
  EXPECT_NE(range_violation(E, std::nan("")), "");
  EXPECT_NE(range_violation(*spec_in(prony_param_specs(), "G2"), -1), "");
  EXPECT_EQ(range_violation(*spec_in(prony_param_specs(), "G2"), 0), "");
  EXPECT_NE(range_violation(*spec_in(failure_param_specs(), "plastic_strain"), 0), "");
}

// Seed 001 (whole-torso punch, Table 1).
TEST(MaterialsRegistry, Seed001MaterialsAreExpressible) {
  const AnyLaw cortical = build("plastic_kinematic", 2000,
                                {{"E", 11.5 * GPa},
                                 {"nu", 0.3},
                                 {"sigma_y", 88 * MPa},
                                 {"E_t", 1.15 * GPa},
                                 {"beta", 0.1},
                                 {"C", 2.5},
                                 {"P", 7}});
  ASSERT_TRUE(std::holds_alternative<PlasticKinematicLaw>(cortical));
  const auto& c = std::get<PlasticKinematicLaw>(cortical);
  EXPECT_EQ(c.params().sigma_y, 88 * MPa);
  EXPECT_EQ(c.params().P, 7);
  EXPECT_NEAR(c.shear_modulus(), 11.5 * GPa / 2.6, 1);
  EXPECT_NEAR(c.plastic_modulus(), 11.5 * 1.15 / (11.5 - 1.15) * GPa, 1);
  expect_failure_value("plastic_strain", 0.02);

  const AnyLaw trabecular = build("plastic_kinematic", 1000,
                                  {{"E", 40 * MPa},
                                   {"nu", 0.45},
                                   {"sigma_y", 2.2 * MPa},
                                   {"E_t", 1 * MPa},
                                   {"beta", 0.1},
                                   {"C", 2.5},
                                   {"P", 7}});
  EXPECT_TRUE(std::holds_alternative<PlasticKinematicLaw>(trabecular));
  expect_failure_value("plastic_strain", 0.03);

  // sternum and vertebrae: no hardening given -> E_t = 0 (perfect plasticity), no rate effect
  const AnyLaw sternum =
      build("plastic_kinematic", 2000, {{"E", 9.86 * GPa}, {"nu", 0.3}, {"sigma_y", 66.7 * MPa}});
  const auto& st = std::get<PlasticKinematicLaw>(sternum);
  EXPECT_EQ(st.params().E_t, 0);
  EXPECT_EQ(st.params().C, 0);
  EXPECT_EQ(st.params().beta, 0);
  EXPECT_TRUE(std::holds_alternative<PlasticKinematicLaw>(
      build("plastic_kinematic", 2000, {{"E", 12 * GPa}, {"nu", 0.3}, {"sigma_y", 100 * MPa}})));

  // soft tissue and the two organ lumps: elastic
  for (const auto& [rho, E, nu] : {std::tuple{900.0, 0.5 * MPa, 0.43}, std::tuple{200.0, 5e3, 0.45},
                                   std::tuple{1000.0, 13 * MPa, 0.4}}) {
    const AnyLaw law = build("elastic", rho, {{"E", E}, {"nu", nu}});
    ASSERT_TRUE(std::holds_alternative<ElasticLaw>(law));
    const auto& e = std::get<ElasticLaw>(law);
    const real G = E / (2 * (1 + nu)), K = E / (3 * (1 - 2 * nu));
    EXPECT_NEAR(e.reference_wave_speed(), std::sqrt((K + 4 * G / 3) / rho), 1e-9);
  }

  // liver: 2nd-order Mooney-Rivlin
  const AnyLaw liver =
      build("mooney_rivlin", 1040,
            {{"nu", 0.49}, {"C10", 6206}, {"C01", 6206}, {"C20", 3492}, {"C02", 3492}, {"C11", 0}});
  ASSERT_TRUE(std::holds_alternative<MooneyRivlinLaw>(liver));
  EXPECT_NEAR(std::get<MooneyRivlinLaw>(liver).bulk_modulus(), 2 * 24824.0 * 1.49 / (3 * 0.02),
              1e-6);
  expect_failure_value("max_principal_strain", 0.3);

  // fist: rigid, only density / mass
  EXPECT_NE(find_law("rigid"), nullptr);
}

// Seed 000 (liver and kidney models): kidney cortex and liver parenchyma are MR + Prony.
// The printed Prony constants are G0 = 3.77e-4 MPa (no decay constant given: a term with
// beta = 0), G1 = 6.31e-4 MPa, beta1 = 0.28e-3 1/s, G2 = 7.11e-4 MPa, beta2 = 3e-3 1/s;
// here they become G1..G3 / beta1..beta3.
TEST(MaterialsRegistry, Seed000MaterialsAreExpressible) {
  const std::vector<PronyTerm> prony{
      {3.77e-4 * MPa, 0}, {6.31e-4 * MPa, 0.28e-3}, {7.11e-4 * MPa, 3e-3}};
  for (const PronyTerm& t : prony) {
    EXPECT_EQ(range_violation(*spec_in(prony_param_specs(), "G1"), t.G), "");
    EXPECT_EQ(range_violation(*spec_in(prony_param_specs(), "beta1"), t.beta), "");
  }
  const AnyLaw cortex = build("mooney_rivlin", 1000,
                              {{"nu", 0.49999},
                               {"C10", 0.02824 * MPa},
                               {"C01", 0.02886 * MPa},
                               {"C11", 0.002131 * MPa},
                               {"C20", 2.31e-4 * MPa},
                               {"C02", 2.31e-4 * MPa}},
                              prony);
  ASSERT_TRUE(std::holds_alternative<Viscoelastic<MooneyRivlinLaw>>(cortex));
  const auto& vc = std::get<Viscoelastic<MooneyRivlinLaw>>(cortex);
  EXPECT_EQ(vc.params().count, 3);
  EXPECT_EQ(vc.base().params().C11, 0.002131 * MPa);

  const AnyLaw parenchyma = build("mooney_rivlin", 1100,
                                  {{"nu", 0.4999},
                                   {"C10", 0.0222 * MPa},
                                   {"C01", 0.0214 * MPa},
                                   {"C11", 0.02601 * MPa},
                                   {"C20", 0.021245 * MPa},
                                   {"C02", 0.02672 * MPa}},
                                  prony);
  EXPECT_TRUE(std::holds_alternative<Viscoelastic<MooneyRivlinLaw>>(parenchyma));
  // hepatic vein: Ogden (MAT_077_O), one term; mu2, mu3 default to 0, so G0 = mu1 alpha1 / 2
  const AnyLaw vein =
      build("ogden", 1100, {{"nu", 0.4999}, {"mu1", 0.0196 * MPa}, {"alpha1", 10.3043}});
  ASSERT_TRUE(std::holds_alternative<OgdenLaw>(vein));
  const auto& ov = std::get<OgdenLaw>(vein);
  EXPECT_EQ(ov.params().mu1, 0.0196 * MPa);
  EXPECT_EQ(ov.params().alpha1, 10.3043);
  EXPECT_EQ(ov.params().mu2, 0);
  EXPECT_EQ(ov.term_count(), 1);
  const real G0 = 0.5 * 0.0196 * MPa * 10.3043;
  EXPECT_NEAR(ov.shear_modulus(), G0, 1e-9 * G0);
  EXPECT_NEAR(ov.bulk_modulus(), 2 * G0 * 1.4999 / (3 * 0.0002), 1e-9 * G0 / 0.0002);
  // the same vein with Prony terms
  const AnyLaw vein_visco =
      build("ogden", 1100, {{"nu", 0.4999}, {"mu1", 0.0196 * MPa}, {"alpha1", 10.3043}}, prony);
  ASSERT_TRUE(std::holds_alternative<Viscoelastic<OgdenLaw>>(vein_visco));
  EXPECT_EQ(std::get<Viscoelastic<OgdenLaw>>(vein_visco).params().count, 3);
  // blood: elastic, nu = 0.4999
  EXPECT_TRUE(
      std::holds_alternative<ElasticLaw>(build("elastic", 1100, {{"E", 3 * MPa}, {"nu", 0.4999}})));
  // an elastic law with Prony terms
  EXPECT_TRUE(std::holds_alternative<Viscoelastic<ElasticLaw>>(
      build("elastic", 1100, {{"E", 3 * MPa}, {"nu", 0.4999}}, prony)));
}

std::string message_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(MaterialsRegistry, FactoryRejectsWithClearMessages) {
  const ParamValues bone{{"E", 11.5 * GPa}, {"nu", 0.3}, {"sigma_y", 88 * MPa}, {"E_t", 20 * GPa}};
  const std::string et = message_of([&] { make_law("plastic_kinematic", 2000, bone, {}); });
  EXPECT_NE(et.find("E_t"), std::string::npos) << et;
  EXPECT_NE(et.find("smaller than E"), std::string::npos) << et;

  const std::vector<PronyTerm> prony{{1000, 10}};
  const ParamValues ok{{"E", 11.5 * GPa}, {"nu", 0.3}, {"sigma_y", 88 * MPa}};
  const std::string pr = message_of([&] { make_law("plastic_kinematic", 2000, ok, prony); });
  EXPECT_NE(pr.find("Prony"), std::string::npos) << pr;

  const std::string unknown_law = message_of([&] { make_law("no_such_law", 1000, {}, {}); });
  EXPECT_NE(unknown_law.find("unknown material law"), std::string::npos) << unknown_law;
  EXPECT_NE(unknown_law.find("ogden"), std::string::npos) << unknown_law; // lists the known laws
  const std::string g0 = message_of([&] {
    make_law("ogden", 1100, {{"nu", 0.4999}, {"mu1", -0.0196 * MPa}, {"alpha1", 10.3043}}, {});
  });
  EXPECT_NE(g0.find("G0"), std::string::npos) << g0;
  const std::string alpha = message_of([&] {
    make_law("ogden", 1100, {{"nu", 0.4999}, {"mu1", 0.0196 * MPa}, {"alpha1", 0}}, {});
  });
  EXPECT_NE(alpha.find("alpha"), std::string::npos) << alpha;
  EXPECT_NE(message_of([&] {
              make_law("ogden", 1100, {{"nu", 0.4999}}, {});
            }).find("'mu1'"),
            std::string::npos);
  EXPECT_NE(message_of([&] { make_law("rigid", 8000, {}, {}); }).find("rigid"), std::string::npos);
  const std::string unknown_key = message_of([&] {
    make_law("elastic", 900, {{"E", 1e6}, {"nu", 0.3}, {"mu", 1}}, {});
  });
  EXPECT_NE(unknown_key.find("'mu'"), std::string::npos) << unknown_key;
  const std::string missing = message_of([&] { make_law("elastic", 900, {{"E", 1e6}}, {}); });
  EXPECT_NE(missing.find("'nu'"), std::string::npos) << missing;
  const std::string range = message_of([&] {
    make_law("elastic", 900, {{"E", 1e6}, {"nu", 0.5}}, {});
  });
  EXPECT_NE(range.find("nu"), std::string::npos) << range;
  EXPECT_NE(message_of([&] { make_law("elastic", 0, {{"E", 1e6}, {"nu", 0.3}}, {}); }), "");
  EXPECT_NE(message_of([&] {
              make_law("mooney_rivlin", 1000, {{"nu", 0.49}, {"C10", -5}, {"C01", 2}}, {});
            }),
            "");
  const std::vector<PronyTerm> seven(7, PronyTerm{100, 1});
  EXPECT_NE(message_of([&] { make_law("elastic", 900, {{"E", 1e6}, {"nu", 0.3}}, seven); }), "");
  // terms with G = 0 contribute nothing and are dropped
  const std::vector<PronyTerm> zeros(6, PronyTerm{0, 0});
  EXPECT_TRUE(std::holds_alternative<ElasticLaw>(
      make_law("elastic", 900, {{"E", 1e6}, {"nu", 0.3}}, zeros)));
}

} // namespace
} // namespace blunt

namespace blunt {
namespace {

// The smallest valid parameter set of each law, and the type its catalogue row must build, with
// and without Prony terms. Written out here, not taken from the catalogue, so a row whose
// factory builds another law (or none) fails.
struct ExpectedLaw {
  std::string_view name;
  ParamValues params;
  std::size_t plain_index;                // AnyLaw alternative without Prony terms
  std::optional<std::size_t> prony_index; // with Prony terms; nullopt: the law takes none
};

const std::vector<ExpectedLaw>& expected_laws() {
  static const std::vector<ExpectedLaw> laws{
      {"elastic", {{"E", 1e6}, {"nu", 0.3}}, 0, 3},
      {"mooney_rivlin", {{"nu", 0.49}, {"C10", 1e3}, {"C01", 1e3}}, 1, 4},
      {"ogden", {{"nu", 0.49}, {"mu1", 1e3}}, 2, 5},
      {"plastic_kinematic", {{"E", 1e9}, {"nu", 0.3}, {"sigma_y", 1e6}}, 6, std::nullopt},
      {"blatz_ko_foam", {{"mu", 1e3}}, 7, std::nullopt},
  };
  return laws;
}

TEST(MaterialsRegistry, EveryCataloguedLawBuildsItsOwnType) {
  static_assert(std::is_same_v<std::variant_alternative_t<0, AnyLaw>, ElasticLaw>);
  static_assert(
      std::is_same_v<std::variant_alternative_t<4, AnyLaw>, Viscoelastic<MooneyRivlinLaw>>);
  static_assert(std::is_same_v<std::variant_alternative_t<6, AnyLaw>, PlasticKinematicLaw>);
  const std::vector<PronyTerm> prony{{1000, 10}};
  for (const LawDescription& row : law_catalogue()) {
    SCOPED_TRACE(std::string(row.name));
    EXPECT_NE(row.build, nullptr);
    if (row.name == "rigid") {
      EXPECT_THROW(make_law(row.name, 1000, {}, {}), std::invalid_argument);
      continue;
    }
    const auto expected = std::find_if(expected_laws().begin(), expected_laws().end(),
                                       [&](const ExpectedLaw& e) { return e.name == row.name; });
    ASSERT_NE(expected, expected_laws().end()) << "a catalogued law without a test row";
    EXPECT_EQ(make_law(row.name, 1000, expected->params, {}).index(), expected->plain_index);
    EXPECT_EQ(row.accepts_prony, expected->prony_index.has_value());
    if (expected->prony_index) {
      EXPECT_EQ(make_law(row.name, 1000, expected->params, prony).index(), *expected->prony_index);
    }
  }
  EXPECT_EQ(law_catalogue().size(), expected_laws().size() + 1); // and rigid
}

TEST(MaterialsRegistry, UnknownLawThrowsAndNamesTheKnownOnes) {
  for (std::string_view name : {"", "Elastic", "neo_hookean", "plastic"}) {
    SCOPED_TRACE(std::string(name));
    try {
      make_law(name, 1000, {{"E", 1e6}, {"nu", 0.3}}, {});
      ADD_FAILURE() << "built a law";
    } catch (const std::invalid_argument& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find("unknown material law '" + std::string(name) + "'"), std::string::npos)
          << what;
      EXPECT_NE(what.find("elastic, mooney_rivlin, ogden, plastic_kinematic, rigid"),
                std::string::npos)
          << what;
    }
  }
}

TEST(MaterialsRegistry, OutOfRangeValuesAreRefusedByTheFactoryFromTheDeclarations) {
  // The declared ranges, not a copy in the factory: density > 0, nu in (-1, 0.5), Prony G >= 0.
  EXPECT_THROW(make_law("elastic", -1, {{"E", 1e6}, {"nu", 0.3}}, {}), std::invalid_argument);
  EXPECT_THROW(make_law("elastic", 1000, {{"E", 1e6}, {"nu", -1}}, {}), std::invalid_argument);
  EXPECT_THROW(make_law("plastic_kinematic", 1000,
                        {{"E", 1e9}, {"nu", 0.3}, {"sigma_y", 1e6}, {"beta", 1.5}}, {}),
               std::invalid_argument);
  const std::vector<PronyTerm> negative{{-1, 10}};
  EXPECT_THROW(make_law("elastic", 1000, {{"E", 1e6}, {"nu", 0.3}}, negative),
               std::invalid_argument);
  const std::vector<PronyTerm> unused_but_negative{{0, -1}}; // G = 0 is left out, but checked
  EXPECT_THROW(make_law("elastic", 1000, {{"E", 1e6}, {"nu", 0.3}}, unused_but_negative),
               std::invalid_argument);
  const std::vector<PronyTerm> negative_beta{{100, -1}};
  EXPECT_THROW(make_law("elastic", 1000, {{"E", 1e6}, {"nu", 0.3}}, negative_beta),
               std::invalid_argument);
}

} // namespace
} // namespace blunt
