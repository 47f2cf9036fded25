#!/bin/bash
# Which cup sizes the adaptive_grasp demonstrations grasp: for each rim radius
# and height, record side.demo.yaml and top.demo.yaml on a demo scene with
# that cup (poses scaled to the height) and run each recorded pick program on
# the same scene randomized +-2 cm, seeds 0-3; goal held: c1 (ground truth).
# Usage: scenarios/adaptive_grasp/measure_cup_sizes.sh OUT_DIR (from the checkout, after scripts/build)
set -u
A=$(cd "$(dirname "$0")" && pwd); R="$A/../../build/bin/roboflow"
out=${1:?usage: measure_cup_sizes.sh OUT_DIR}; mkdir -p "$out"; cd "$out"
for r in 0.03 0.035 0.0375 0.04 0.0425; do for h in 0.09 0.12; do
  d=r${r}_h${h}; mkdir -p $d
  sed "s/radius: 0.035, height: 0.10/radius: $r, height: $h/" $A/side_works.scenario.yaml > $d/cup.scenario.yaml
  sed "s/radius: 0.035, height: 0.10/radius: $r, height: $h/" $A/demo.scenario.yaml > $d/demo.scenario.yaml
  half=$(python3 -c "print(round($h/2,4))")
  for g in side top; do
    cp $A/$g.demo.yaml $d/$g.demo.yaml
    # top: 2 cm below the rim, approach/lift 10 cm above the rim
    if [ $g = top ]; then sed -i "s/0.0, 0.0, 0.03\]/0.0, 0.0, $(python3 -c "print(round($h/2-0.02,4))")]/; s/0.0, 0.0, 0.15\]/0.0, 0.0, $(python3 -c "print(round($h/2+0.1,4))")]/g" $d/$g.demo.yaml; fi
    if $R demo $d/$g.demo.yaml -o $d/${g}_out > $d/${g}_demo.log 2>&1; then
      res=""
      for s in 0 1 2 3; do
        $R run $d/${g}_out/${g}_pick.flow.yaml $d/cup.scenario.yaml --seed $s --out $d/${g}_run$s > $d/${g}_run$s.log 2>&1
        res="$res $(python3 -c "
import json;r=json.load(open('$d/${g}_run$s/result.json'));print(str(r['goal']))")"
      done
      echo "rim $(python3 -c "print(round(200*$r,1))") cm x $(python3 -c "print(round(100*$h))") cm $g: held in seeds 0-3:$res"
    else
      echo "rim $(python3 -c "print(round(200*$r,1))") cm x $(python3 -c "print(round(100*$h))") cm $g: demonstration refused: $(grep -o 'error\[demo\].*' $d/${g}_demo.log | head -1 | cut -c1-160)"
    fi
  done
done; done
