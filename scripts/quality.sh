#!/usr/bin/env bash
# Regenerates the quality ladders of docs/quality.md (release build): the phantom demo, one real
# CT (CERR head and neck, DICOM) and one CTA (aorta crop). CSVs and plots go to docs/quality/.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
bash scripts/install-deps.sh
cmake --preset release
cmake --build --preset release --target easel
data="${EASEL_DATA_DIR:-$root/../shared/data}"
out=docs/quality
mkdir -p "$out"
export LP_NUM_THREADS="${LP_NUM_THREADS:-2}"
easel=build/release/app/easel
size="${SIZE:-128}"
$easel quality scenes/phantom-torso.json --size "${size}x${size}" -o "$out/phantom.csv"
$easel quality "$data/ct-dicom-headneck-cerr/dicom" --preset ct-bone --size "${size}x${size}" \
  -o "$out/ct.csv"
$easel quality "$data/cta-aorta-chest-totalseg/aorta_crop/ct_cropped.nii.gz" --preset ct-vessels \
  --size "${size}x${size}" -o "$out/cta.csv"
for n in phantom ct cta; do
  /usr/bin/python3 scripts/quality_plot.py "$out/$n.csv" "$out/$n.png" "easel quality: $n"
done
/usr/bin/python3 scripts/quality_report.py
