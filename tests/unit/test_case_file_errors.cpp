// Bad case files, one row each: the mutated case, the dotted key the error must name, a fragment
// of its message and the line it must point at. Every row also checks that the error names the
// file, a line and a fix.
#include "../support/case_texts.hpp"
#include "app/case/case_file.hpp"
#include "model/core/error.hpp"

#include <gtest/gtest.h>
#include <ostream>

namespace blunt {
namespace {

using namespace blunt::testing;

struct BadCase {
  std::string name;                   // printable test name
  std::string text;                   // the case file
  std::string key;                    // the dotted key the error names ("" for the whole file)
  std::vector<std::string> fragments; // each in the message (problem and fix)
  std::string line_of; // the error's line is the first one containing this; "" for any
};

void PrintTo(const BadCase& c, std::ostream* out) {
  *out << c.name;
}

const std::string steel_without_E = run_block + R"(
[[material]]
name = "steel"
law = "elastic"
density = 7850
nu = 0.3
)" + bar;
const std::string bar_without_geometry =
    run_block + steel + "\n[[part]]\nname = \"bar\"\nmaterial = \"steel\"\n";

// The minimal case with a rigid impactor above the bar, its rigid table ending in `stop_entry`.
std::string impactor(const std::string& stop_entry) {
  return minimal +
         "\n[[material]]\nname = \"iron\"\nlaw = \"rigid\"\ndensity = 7850\n"
         "\n[[part]]\nname = \"plate\"\nmaterial = \"iron\"\n"
         "block = { origin = [0, 0, 1], size = [1, 1, 1], divisions = [1, 1, 1] }\n"
         "rigid = { velocity = [0, 0, -1], " +
         stop_entry + " }\n";
}

std::vector<BadCase> bad_cases() {
  return {
      {"UnknownKeyIsNamedWithTheAllowedOnes",
       minimal + "density_scale = 2\n",
       "part[1].density_scale",
       {"unknown key 'density_scale'",
        "allowed keys here: name, material, formulation, block, mesh"},
       "density_scale"},
      {"MisspeltKeyGetsASuggestionEvenWhenTheRealOneIsMissing",
       replaced(steel_without_E, "nu = 0.3", "Ee = \"210 GPa\"\nnu = 0.3"),
       "material[1].Ee",
       {"did you mean 'E'?"},
       "Ee ="},
      {"UnknownSectionIsNamed",
       minimal + "\n[airbag]\npressure = 1\n",
       "airbag",
       {"allowed keys here: title, run, material, part"},
       "[airbag]"},
      {"MissingKeyNamesTheTableLine",
       steel_without_E,
       "material[1].E",
       {"missing required key 'E' (Young's modulus)"},
       "[[material]]"},
      {"MissingRunSection", steel + bar, "run", {"end_time"}, ""},
      {"WrongDimensionSaysWhatWasExpected",
       replaced(minimal, "\"210 GPa\"", "\"6 m/s\""),
       "material[1].E",
       {"expected a pressure (Pa), got a velocity (m/s)"},
       "E = \"6 m/s\""},
      {"WrongDimensionInAVectorNamesTheComponent",
       replaced(minimal, "\"10 mm\", \"10 mm\"]", "\"10 ms\", \"10 mm\"]"),
       "part[1].block.size",
       {"component y: expected a length (m), got a time (s)"},
       ""},
      {"UnknownUnitIsRejected",
       replaced(minimal, "\"210 GPa\"", "\"210 Gpa\""),
       "material[1].E",
       {"unknown unit 'Gpa'"},
       ""},
      {"OutOfRangeUsesTheSpecRange",
       replaced(minimal, "nu = 0.3", "nu = 0.5"),
       "material[1].nu",
       {"(-1, 0.5)"},
       "nu = 0.5"},
      {"NonPositiveDensityIsRejected",
       replaced(minimal, "\"7850 kg/m^3\"", "0"),
       "material[1].density",
       {"greater than 0"},
       ""},
      {"NonPositiveEndTimeIsRejected",
       "[run]\nend_time = \"-1 ms\"\n" + steel + bar,
       "run.end_time",
       {"positive"},
       "end_time"},
      {"UnknownLawGetsASuggestionAndTheList",
       replaced(minimal, "\"elastic\"", "\"elastc\""),
       "material[1].law",
       {"did you mean 'elastic'?", "mooney_rivlin"},
       "law ="},
      {"CrossParameterRuleOfTheLawIsReported",
       plastic_rib + "E_t = \"20 GPa\"\n" + rib_part,
       "material[1]",
       {"smaller than E"},
       "[[material]]"},
      {"ViscoelasticNeedsBothKeysOfATerm",
       inserted_before(minimal, "\n[[part]]", "viscoelastic = { G1 = \"1 kPa\" }\n"),
       "material[1].viscoelastic.beta1",
       {"has G1 but no beta1"},
       ""},
      {"AYieldStressNeedsItsTerm",
       inserted_before(
           minimal, "\n[[part]]",
           "viscoelastic = { G1 = \"1 kPa\", beta1 = \"1 1/s\", yield2 = \"1 kPa\" }\n"),
       "material[1].viscoelastic.yield2",
       {"has a yield stress but no G2 and beta2", "beta2 = \"0 1/s\""},
       ""},
      {"ANegativeYieldStressIsOutOfRange",
       inserted_before(
           minimal, "\n[[part]]",
           "viscoelastic = { G1 = \"1 kPa\", beta1 = \"0 1/s\", yield1 = \"-1 kPa\" }\n"),
       "material[1].viscoelastic.yield1",
       {"yield1"},
       ""},
      {"ViscoelasticOnlyForHyperelasticLaws",
       plastic_rib + "viscoelastic = { G1 = \"1 kPa\", beta1 = \"1 1/s\" }\n" + bar,
       "material[1].viscoelastic",
       {"takes no viscoelastic"},
       "viscoelastic ="},
      {"FailureTakesOneCriterion",
       inserted_before(minimal, "\n[[part]]",
                       "failure = { plastic_strain = 0.02, max_principal_strain = 0.3 }\n"),
       "material[1].failure.max_principal_strain",
       {"takes one criterion"},
       "failure ="},
      {"DamageOnlyForHyperelasticLaws",
       plastic_rib + "damage = { max_damage = 0.3 }\n" + bar,
       "material[1].damage",
       {"takes no damage"},
       "damage ="},
      {"DamageMustStayBelowOne",
       inserted_before(minimal, "\n[[part]]", "damage = { onset_strain = 0.1, max_damage = 1 }\n"),
       "material[1].damage.max_damage",
       {"[0, 1)"},
       "damage ="},
      {"UnknownDamageKeyGetsASuggestion",
       inserted_before(minimal, "\n[[part]]", "damage = { onset = 0.1, max_damage = 0.5 }\n"),
       "material[1].damage.onset",
       {"unknown key 'onset'", "onset_strain"},
       "damage ="},
      {"PerfusionOfAnUnknownPart",
       minimal + "\n[[perfusion]]\nname = \"blood\"\npart = \"liver\"\nbulk_modulus = \"1 MPa\"\n",
       "perfusion[1].part",
       {"unknown part 'liver'"},
       "part = \"liver\""},
      {"PerfusionNeedsABulkModulus",
       minimal + "\n[[perfusion]]\nname = \"blood\"\npart = \"bar\"\npressure = \"1 kPa\"\n",
       "perfusion[1].bulk_modulus",
       {"missing required key 'bulk_modulus'"},
       "[[perfusion]]"},
      {"PerfusionPressureIsAPressure",
       minimal + "\n[[perfusion]]\nname = \"blood\"\npart = \"bar\"\npressure = \"1 kg\"\n"
                 "bulk_modulus = \"1 MPa\"\n",
       "perfusion[1].pressure",
       {"expected a pressure (Pa), got a mass (kg)"},
       "pressure ="},
      {"PerfusionOnARigidPart",
       minimal + "\n[[material]]\nname = \"iron\"\nlaw = \"rigid\"\ndensity = 7850\n"
                 "\n[[part]]\nname = \"anvil\"\nmaterial = \"iron\"\n"
                 "block = { size = [1, 1, 1], divisions = [1, 1, 1] }\n"
                 "\n[[perfusion]]\nname = \"blood\"\npart = \"anvil\"\nbulk_modulus = \"1 MPa\"\n",
       "perfusion[1].part",
       {"part 'anvil' is rigid", "name a deformable part"},
       "part = \"anvil\""},
      {"CapsuleThicknessIsBounded",
       minimal + "\n[[capsule]]\nname = \"skin\"\npart = \"bar\"\nthickness = \"2 cm\"\n"
                 "E = \"50 MPa\"\n",
       "capsule[1].thickness",
       {"[0, 0.01]"},
       "thickness ="},
      {"CapsuleNeedsItsModulus",
       minimal + "\n[[capsule]]\nname = \"skin\"\npart = \"bar\"\nthickness = \"0.05 mm\"\n",
       "capsule[1].E",
       {"missing required key 'E'"},
       "[[capsule]]"},
      {"CapsuleFailureStrainIsPositive",
       minimal + "\n[[capsule]]\nname = \"skin\"\npart = \"bar\"\nthickness = \"0.05 mm\"\n"
                 "E = \"50 MPa\"\nfailure_strain = 0\n",
       "capsule[1].failure_strain",
       {"greater than 0"},
       "failure_strain ="},
      {"EffectNamesAreUnique",
       minimal + "\n[[perfusion]]\nname = \"skin\"\npart = \"bar\"\nbulk_modulus = \"1 MPa\"\n"
                 "\n[[capsule]]\nname = \"skin\"\npart = \"bar\"\nthickness = \"0.05 mm\"\n"
                 "E = \"50 MPa\"\n",
       "capsule[1].name",
       {"duplicate perfusion or capsule name 'skin'"},
       ""},
      {"EffectNameMustFitACsvColumn",
       minimal + "\n[[perfusion]]\nname = \"the blood\"\npart = \"bar\"\nbulk_modulus = 1e6\n",
       "perfusion[1].name",
       {"does not fit in a CSV column name"},
       "name = \"the blood\""},
      {"UnknownMaterialOfAPart",
       replaced(minimal, "material = \"steel\"", "material = \"steal\""),
       "part[1].material",
       {"did you mean 'steel'?"},
       "material = \"steal\""},
      {"UnknownPartOfAFix",
       minimal + "\n[[fix]]\npart = \"rod\"\n",
       "fix[1].part",
       {"unknown part 'rod'"},
       "part = \"rod\""},
      {"FixWithoutASelection",
       minimal + "\n[[fix]]\ndofs = [\"x\"]\n",
       "fix[1].part",
       {"no nodes selected"},
       ""},
      {"FixWithTwoSelections",
       minimal + "\n[[fix]]\npart = \"bar\"\nnode_set = \"left\"\n",
       "fix[1]",
       {"more than one node selection"},
       ""},
      {"UnknownDof",
       minimal + "\n[[fix]]\npart = \"bar\"\ndofs = [\"x\", \"w\"]\n",
       "fix[1].dofs",
       {"unknown component 'w'"},
       ""},
      {"InvertedBox",
       minimal + "\n[[fix]]\nbox = { min = [1, 0, 0], max = [0, 1, 1] }\n",
       "fix[1].box.max",
       {"max is below min along x"},
       ""},
      {"HistoryBoundaryMustExist",
       minimal + "\n[[fix]]\nname = \"left\"\npart = \"bar\"\n" +
           "\n[[history]]\nname = \"r\"\nboundary = \"right\"\n",
       "history[1].boundary",
       {"'left'"},
       "boundary ="},
      {"DuplicateNamesAreRejected",
       minimal + steel,
       "material[2].name",
       {"duplicate material name 'steel'"},
       ""},
      {"TwoGeometrySources",
       inserted_before(minimal, "block = {", "mesh = { file = \"bar.msh\" }\n"),
       "part[1].mesh",
       {"has both block and mesh"},
       ""},
      {"BlockAndSurface",
       inserted_before(minimal, "block = {",
                       "surface = { file = \"bar.stl\", element_size = 0.01 }\n"),
       "part[1].surface",
       {"has both block and surface"},
       ""},
      {"MeshFileMustExist",
       bar_without_geometry + "mesh = { file = \"nowhere.msh\" }\n",
       "part[1].mesh.file",
       {"nowhere.msh"},
       ""},
      {"PartWithoutGeometryListsTheSources",
       bar_without_geometry,
       "part[1].block",
       {"shape = {"},
       ""},
      {"RigidTableOnlyForRigidMaterials",
       minimal + "rigid = { mass = \"1 kg\" }\n",
       "part[1].rigid",
       {"only for parts of a rigid material"},
       ""},
      {"StopNeedsATravelOrACompression",
       impactor("stop = { of = \"bar\" }"),
       "part[2].rigid.stop.travel",
       {"exactly one of travel and compression", "compression = 0.3 with of"},
       "stop ="},
      {"StopNeedsNotBothTravelAndCompression",
       impactor("stop = { travel = \"1 mm\", compression = 0.3, of = \"bar\" }"),
       "part[2].rigid.stop.compression",
       {"exactly one of travel and compression"},
       "stop ="},
      {"StopCompressionIsAFraction",
       impactor("stop = { compression = 1.5, of = \"bar\" }"),
       "part[2].rigid.stop.compression",
       {"compression"},
       "stop ="},
      {"StopCompressionNamesAKnownPart",
       impactor("stop = { compression = 0.3, of = \"bra\" }"),
       "part[2].rigid.stop.of",
       {"unknown part 'bra'", "known parts: 'bar'"},
       "stop ="},
      {"StopOfWithoutCompression",
       impactor("stop = { travel = \"1 mm\", of = \"bar\" }"),
       "part[2].rigid.stop.of",
       {"no compression here", "remove of"},
       "stop ="},
      {"DivisionsMustBeIntegers",
       replaced(minimal, "[20, 2, 2]", "[20, 2.5, 2]"),
       "part[1].block.divisions",
       {"expected an integer, got a number"},
       ""},
      {"ThreadsMustBeAnInteger",
       "[run]\nend_time = 1e-3\nthreads = \"4\"\n" + steel + bar,
       "run.threads",
       {"expected an integer"},
       ""},
      {"ThreadsOutOfRange",
       "[run]\nend_time = 1e-3\nthreads = -1\n" + steel + bar,
       "run.threads",
       {"[0, 4096]"},
       "threads"},
      {"GravityNeedsThreeComponents",
       minimal + "\n[gravity]\nacceleration = [0, -9.81]\n",
       "gravity.acceleration",
       {"expected 3 components"},
       ""},
      {"TomlSyntaxErrorGivesTheLine",
       run_block + "dt_safety = = 0.9\n" + steel + bar,
       "",
       {"TOML syntax error"},
       "dt_safety = = 0.9"},
      {"RiseTimeOnlyForPrescribedVelocities",
       minimal + "\n[[initial_velocity]]\npart = \"bar\"\nvelocity = [0, 0, \"-2 m/s\"]\n"
                 "rise_time = \"0.5 ms\"\n",
       "initial_velocity[1].rise_time",
       {"unknown key 'rise_time'"},
       "rise_time"},
      {"NegativeRiseTime",
       minimal + "\n[[prescribed_velocity]]\npart = \"bar\"\nvelocity = [0, 0, \"-2 m/s\"]\n"
                 "rise_time = \"-0.5 ms\"\n",
       "prescribed_velocity[1].rise_time",
       {"at least 0"},
       "rise_time"},
      {"NegativeGapOfAPlacement",
       minimal + "\n[[part]]\nname = \"cap\"\nmaterial = \"steel\"\nblock = { size = [1, 1, 1], "
                 "divisions = [1, 1, 1] }\nplace = { above = \"bar\", gap = \"-1 mm\" }\n",
       "part[2].place.gap",
       {"at least 0"},
       "place ="},
      {"UnknownFormulation",
       replaced(bar, "material = \"steel\"", "material = \"steel\"\nformulation = \"tet10\"")
           .insert(0, run_block + steel),
       "part[1].formulation",
       {"use one of tet4, tet4_anp"},
       "formulation ="},
      {"UnknownLiverContactMethod",
       run_block + "\n[torso]\ndata = \"nowhere\"\nliver_contact = \"glue\"\n",
       "torso.liver_contact",
       {"use one of penalty, kinematic, tied"},
       "liver_contact ="},
  };
}

class BadCaseFile : public ::testing::TestWithParam<BadCase> {};

TEST_P(BadCaseFile, IsRefusedNamingTheKeyLineAndAFix) {
  const BadCase& c = GetParam();
  const std::string path = "/cases/case.toml"; // only named in messages: nothing is read
  try {
    parse_case_text(c.text, path);
    ADD_FAILURE() << "no InputError for:\n" << c.text;
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_EQ(e.where().file, path);
    EXPECT_EQ(e.where().key, c.key) << what;
    EXPECT_GT(e.where().line, 0) << what;
    if (!c.line_of.empty()) {
      EXPECT_EQ(e.where().line, line_with(c.text, c.line_of)) << what;
    }
    EXPECT_NE(what.find("\n  fix: "), std::string::npos) << what;
    for (const std::string& fragment : c.fragments)
      EXPECT_NE(what.find(fragment), std::string::npos) << fragment << " in:\n" << what;
  }
}

INSTANTIATE_TEST_SUITE_P(CaseFile, BadCaseFile, ::testing::ValuesIn(bad_cases()),
                         [](const ::testing::TestParamInfo<BadCase>& info) {
                           return info.param.name;
                         });

} // namespace
} // namespace blunt
