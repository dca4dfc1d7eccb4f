#!/usr/bin/env bash
# The MRI head of Figure 10 as DICOM: writes mricron-data's ch2 and ch2bet as DICOM series with
# pydicom (write_dicom.py, a file a slice in shuffled order; the head RLE-compressed and stored
# rescaled), imports each folder and renders the head cut open over the brain. Prints each step's
# time.
#
#   samples/dicom/render.sh [BUILD]      # writes BUILD/samples/dicom.png
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
build=${1:-build}
[[ $build = /* ]] || build=$root/$build
volt=$build/bin/volt
here=$root/samples/dicom
templates=/usr/share/mricron/templates
[ -f "$templates/ch2.nii.gz" ] || { echo "dicom: needs $templates: apt-get install mricron-data" >&2; exit 1; }
series=$build/samples/dicom-series
rm -rf "$series"
mkdir -p "$series"
label=dicom
source "$root/samples/step.sh"
step write /usr/bin/python3 "$here/write_dicom.py" "$templates/ch2.nii.gz" "$series/head" --shuffle --rle --rescale
step write /usr/bin/python3 "$here/write_dicom.py" "$templates/ch2bet.nii.gz" "$series/brain" --shuffle
step import "$volt" import "$series/head" -o "$here/head.vdb"
step import "$volt" import "$series/brain" -o "$here/brain.vdb"
step render "$volt" render "$here/scene.toml" -o "$build/samples/dicom.png"
echo "dicom: image $build/samples/dicom.png"
