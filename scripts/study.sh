#!/usr/bin/env bash
# The validation and calibration studies behind docs/validation/calibration.md, one command per
# study. A study's report, figures and runs go to out/studies/<name>/ (not committed); the
# designed solver runs are cached in out/studies/cache/, so studies that share runs (and a
# study run twice) do not run them again.
#
#   scripts/study.sh --list           # the studies, with their commands
#   scripts/study.sh NAME [NAME...]   # run them (build/app/blunt, built by scripts/build.sh)
#
# Times on 2 cores: the coarse liver studies take 10-40 min and the kidney ones 1-2 h
# (docs/validation/calibration.md gives the runs and times of each); the Viano torso set 40-70
# min (cases/validation/README.md).
set -euo pipefail
cd "$(dirname "$0")/.."

liver=cases/validation/sparks2007_liver_calibration.toml
kidney=cases/validation/umale_kidney_calibration.toml
coarse_liver=(--set 'part[liver].surface.element_size="20 mm"')
coarse_kidney=(--set 'part[kidney].surface.element_size="8 mm"')
# The kidney set designs its runs at 8 mm ([design]); these studies designed them at 5 mm.
design_5mm_kidney=(--design-set 'part[kidney].surface.element_size="5 mm"')
sliding=(--set 'torso.soft_tissue_contact="kinematic"')
# The abdominal lump at the small-strain modulus of seed 001's liver (cases/validation/README.md).
seed_liver_lump=(--set 'material[abdominal_organs].E="74.5 kPa"')
# The rib cortex's effective modulus the Kindig 2009 rib calibration fitted (cases/validation/README.md).
kindig_rib=(--set 'material[rib_cortical].E="1.698 GPa"')

# name | what it asks | the arguments after `blunt`
studies() {
  cat <<'EOF'
sparks_calibration_coarse|liver: the loop, one effect at a time|calibrate LIVER -j 2 --levels 3 COARSE_LIVER
sparks_two_effects_coarse|liver: pairs of effects|calibrate LIVER -j 2 --levels 3 --max-effects 2 COARSE_LIVER
sparks_two_effects_coarse_pl|liver: pairs, piecewise-linear surrogate|calibrate LIVER -j 2 --levels 3 --max-effects 2 --surrogate piecewise_linear COARSE_LIVER
sparks_laid_height_coarse|liver: the laid height alone|calibrate LIVER -j 2 --levels 3 --effects laid_height COARSE_LIVER
sparks_pairs_exploration|liver: two set-up effects as one candidate|calibrate cases/validation/sparks2007_liver_pairs_calibration.toml -j 2 --levels 3 COARSE_LIVER
sparks_arrest_coarse|liver: impactor arrest with matrix stiffness|calibrate LIVER -j 2 --levels 3 --max-effects 2 --effects impactor_arrest,matrix_stiffness COARSE_LIVER
sparks_arrest5_coarse|liver: impactor arrest, 5 levels|calibrate LIVER -j 2 --levels 5 --effects impactor_arrest COARSE_LIVER
sparks_arrest5_coarse_pl|liver: impactor arrest, 5 levels, piecewise-linear|calibrate LIVER -j 2 --levels 5 --effects impactor_arrest --surrogate piecewise_linear COARSE_LIVER
sparks_arrest_laid_coarse|liver: impactor arrest with the laid height|calibrate LIVER -j 2 --levels 3 --max-effects 2 --effects impactor_arrest,laid_height COARSE_LIVER
sparks_arrest_matrix5_coarse_pl|liver: arrest and matrix, 5 levels, piecewise-linear|calibrate LIVER -j 2 --levels 5 --max-effects 2 --effects impactor_arrest,matrix_stiffness --surrogate piecewise_linear COARSE_LIVER
sparks_yielding_coarse|liver: the yielding network with the arrest|calibrate LIVER -j 2 --levels 3 --max-effects 2 --effects yielding_network,impactor_arrest COARSE_LIVER
sparks_yielding_coarse_pl|liver: the same, piecewise-linear|calibrate LIVER -j 2 --levels 3 --max-effects 2 --effects yielding_network,impactor_arrest --surrogate piecewise_linear COARSE_LIVER
sparks_two_resolutions|liver: the default mesh with the coarse runs as a lower fidelity|calibrate LIVER -j 2
umale_calibration_coarse|kidney: the loop at 8 mm|calibrate KIDNEY -j 2 --levels 3 COARSE_KIDNEY
umale_calibration_5mm|kidney: the loop at 5 mm|calibrate KIDNEY -j 2 --levels 3 DESIGN_5MM_KIDNEY
umale_two_effects_8mm|kidney: pairs at 8 mm|calibrate KIDNEY -j 2 --levels 3 --max-effects 2 COARSE_KIDNEY
umale_two_effects_5mm|kidney: organ shape with matrix stiffness at 5 mm|calibrate KIDNEY -j 2 --levels 3 --max-effects 2 --effects organ_shape,matrix_stiffness DESIGN_5MM_KIDNEY
umale_yielding_8mm|kidney: the yielding network with organ shape, 8 mm|calibrate KIDNEY -j 2 --levels 3 --max-effects 2 --effects yielding_network,organ_shape COARSE_KIDNEY
umale_yielding_5mm|kidney: the same at 5 mm|calibrate KIDNEY -j 2 --levels 3 --max-effects 2 --effects yielding_network,organ_shape DESIGN_5MM_KIDNEY
umale_two_resolutions|kidney: the default mesh with the coarse runs as a lower fidelity|calibrate KIDNEY -j 2
viano_pendulum|torso: the Viano 1989 set, bonded soft tissue|validate cases/validation/viano1989_pendulum.toml -j 2
viano_pendulum_sliding|torso: the Viano set, soft tissue sliding|validate cases/validation/viano1989_pendulum.toml -j 2 SLIDING
viano_pendulum_sliding_lump|torso: sliding, abdominal lump at the seed liver's modulus|validate cases/validation/viano1989_pendulum.toml -j 2 SLIDING SEED_LIVER_LUMP
viano_pendulum_ribs_fitted|torso: sliding, the seed liver's lump, the rib cortex fitted on the Kindig ribs|validate cases/validation/viano1989_pendulum.toml -j 2 SLIDING SEED_LIVER_LUMP KINDIG_RIB
kindig_ribs|ribs: the Kindig 2009 whole-rib bending set|validate cases/validation/kindig2009_ribs.toml -j 2
kindig_ribs_calibration|ribs: the loop on the rib cortex, each rib held out|calibrate cases/validation/kindig2009_ribs_calibration.toml -j 2
viano_runs_torso_variant_calibration|torso: the loop on the 15 Viano runs from the sliding, fitted-rib variant: the soft tissue's modulus|calibrate cases/validation/viano1989_runs_torso_variant_calibration.toml -j 2
EOF
}

# The study's arguments as an array: the set names and mesh options filled in.
arguments_of() {
  local line
  line=$(studies | awk -F'|' -v n="$1" '$1 == n { print $3 }')
  [[ -n "$line" ]] || { echo "study.sh: no study named '$1' (scripts/study.sh --list)" >&2; exit 2; }
  local words
  read -r -a words <<<"$line"
  args=()
  for w in "${words[@]}"; do
    case "$w" in
      LIVER) args+=("$liver") ;;
      KIDNEY) args+=("$kidney") ;;
      COARSE_LIVER) args+=("${coarse_liver[@]}") ;;
      COARSE_KIDNEY) args+=("${coarse_kidney[@]}") ;;
      DESIGN_5MM_KIDNEY) args+=("${design_5mm_kidney[@]}") ;;
      SLIDING) args+=("${sliding[@]}") ;;
      SEED_LIVER_LUMP) args+=("${seed_liver_lump[@]}") ;;
      KINDIG_RIB) args+=("${kindig_rib[@]}") ;;
      *) args+=("$w") ;;
    esac
  done
}

if [[ $# -eq 0 || "$1" == "-h" || "$1" == "--help" ]]; then
  sed -n '2,12p' "$0" | sed 's/^# \{0,1\}//'
  exit 0
fi
if [[ "$1" == "--list" ]]; then
  studies | while IFS='|' read -r name what _; do
    arguments_of "$name"
    printf '%-34s %s\n    blunt' "$name" "$what"
    printf ' %q' "${args[@]}"
    printf '\n'
  done
  exit 0
fi

[[ -x build/app/blunt ]] || ./scripts/build.sh
for name in "$@"; do
  arguments_of "$name"
  out="out/studies/$name"
  extra=(-o "$out")
  [[ "${args[0]}" == calibrate ]] && extra+=(--cache out/studies/cache)
  printf '== %s: blunt' "$name"
  printf ' %q' "${args[@]}" "${extra[@]}"
  printf '\n'
  ./build/app/blunt "${args[@]}" "${extra[@]}"
done
