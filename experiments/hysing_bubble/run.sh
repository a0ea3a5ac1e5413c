#!/bin/sh
# The rising-bubble study (README.md): Hysing et al.'s test case 1 with plain multiphase and FIP
# at R = 10 and 20 d (plain multiphase also at 40 d) and test case 2 at R = 10 d, each with three
# stabilisations: the default dynamic stabilisation (ds), its displacement applied to positions
# only (dspos: scheme.stabilisation = ds_positions), and split DS (split: ds_split, the velocity
# change stops a pair's approach only); FIP's runs of these three with its default viscosity,
# within its own phase (effects.viscosity.phases = within). Then (jump) split DS with the
# Laplace jump (effects.surface_tension.form = jump) and the case files' viscosity across the
# interface, both treatments at R = 10, 20 and 40 d. Into ROOT (default runs/hysing_bubble),
# then the figures. A run's folder is caseC_MODEL_STAB_D. Resumable: a run whose folder says completed
# (or broke) is not run again, an interrupted one continues from its last checkpoint. Case 1 at
# R = 40 d is about an hour a run on one core (four runs); the rest about an hour on 2 cores.
#   experiments/hysing_bubble/run.sh [ROOT]
#   FIPSPH_HYSING_RUNS="case1_fip_split_0.0125" experiments/hysing_bubble/run.sh   (a subset)
set -eu
here=$(cd "$(dirname "$0")" && pwd)
top=$(cd "$here/../.." && pwd)
root=${1:-runs/hysing_bubble}
fipsph=${FIPSPH:-$top/build/fipsph}
all=""
for stab in ds dspos split; do
  for model in plain_multiphase fip; do
    all="$all case1_${model}_${stab}_0.025 case1_${model}_${stab}_0.0125 case2_${model}_${stab}_0.025"
  done
done
all="$all case1_plain_multiphase_ds_0.00625 case1_plain_multiphase_split_0.00625"
for model in plain_multiphase fip; do
  all="$all case1_${model}_jump_0.025 case1_${model}_jump_0.0125 case1_${model}_jump_0.00625"
done
runs=${FIPSPH_HYSING_RUNS:-$all}
mkdir -p "$root"
for name in $runs; do
  case_=${name%%_*}
  d=${name##*_}
  rest=${name#*_}
  rest=${rest%_*}
  stab=${rest##*_}
  model=${rest%_*}
  case $case_ in case1 | case2) ;; *) echo "run.sh: $name: the case must be case1 or case2" >&2; exit 2 ;; esac
  case $model in plain_multiphase | fip) ;; *) echo "run.sh: $name: the model must be plain_multiphase or fip" >&2; exit 2 ;; esac
  form=force
  viscosity=""
  case $stab in
    ds) stabilisation=ds ;;
    dspos) stabilisation=ds_positions ;;
    split) stabilisation=ds_split ;;
    jump) stabilisation=ds_split; form=jump ;;
    *) echo "run.sh: $name: the stabilisation must be ds, dspos, split or jump" >&2; exit 2 ;;
  esac
  # the first study's FIP runs: the viscosity within each phase, as they were made
  if [ "$model" = fip ] && [ "$form" = force ]; then viscosity="effects.viscosity.phases=within"; fi
  out=$root/$name
  manifest=$out/manifest.yaml
  # a finished run (completed, or broke: its manifest says when and why) is not run again
  if [ -f "$manifest" ] && grep -qE 'status: "(completed|broke)"' "$manifest"; then continue; fi
  echo "hysing bubble: $case_, $model, $stabilisation, surface tension $form, d = $d m"
  # a run that breaks is a result (the study goes on); one that stopped early (interrupted,
  # killed, stopped at a step limit) continues from its checkpoint, a staging folder included
  partial=$(ls -d "$out".partial-* 2>/dev/null | tail -n 1 || true)
  if [ -f "$out/checkpoint.bin" ]; then
    "$fipsph" resume "$out" --quiet || echo "hysing bubble: $name did not complete: $manifest says why"
  elif [ -n "$partial" ] && [ -f "$partial/checkpoint.bin" ]; then
    "$fipsph" resume "$partial" --quiet || echo "hysing bubble: $name did not complete: see $out or $partial"
  else
    "$fipsph" run "$here/$case_.yaml" --quiet --force --set "resolution=$d" --set "interface.model=$model" \
      --set "scheme.stabilisation=$stabilisation" --set "effects.surface_tension.form=$form" \
      ${viscosity:+--set "$viscosity"} --out "$out" ||
      echo "hysing bubble: $name did not complete: $manifest says why"
  fi
done
/usr/bin/python3 "$here/plot_hysing.py" "$root/hysing_case1.png" "$root" 1
/usr/bin/python3 "$here/plot_hysing.py" "$root/hysing_case2.png" "$root" 2
/usr/bin/python3 "$here/plot_accuracy_cost.py" "$root/hysing_accuracy_cost.png" "$root" ds,dspos,split
/usr/bin/python3 "$here/plot_accuracy_cost.py" "$root/hysing_jump_accuracy_cost.png" "$root" jump
