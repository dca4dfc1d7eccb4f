#!/usr/bin/python3
"""What a DICOM series holds, worked out with pydicom and numpy alone, for the importer's tests:
the files' slices (or one file's frames) ordered by ImagePositionPatient along the normal,
rescaled, as float32 (x fastest) into OUT.raw, and on stdout the voxel-to-RAS+ matrix's 12
numbers (rows of [linear | offset]) and the dimensions.

  dicom_reference.py OUT.raw FILE...
"""
import sys

import numpy as np
import pydicom

LPS = np.diag([-1.0, -1.0, 1.0])


def rescale_of(ds):
    slope = float(getattr(ds, 'RescaleSlope', getattr(ds, 'DoseGridScaling', 1.0)))
    return slope, float(getattr(ds, 'RescaleIntercept', 0.0))


def main():
    out, files = sys.argv[1], sys.argv[2:]
    slices = []  # (position, orientation, spacing, values)
    for f in files:
        ds = pydicom.dcmread(f)
        orientation = np.array([float(v) for v in ds.ImageOrientationPatient])
        position = np.array([float(v) for v in ds.ImagePositionPatient])
        spacing = [float(v) for v in ds.PixelSpacing]
        slope, intercept = rescale_of(ds)
        values = ds.pixel_array.astype(np.float64) * slope + intercept
        if int(getattr(ds, 'NumberOfFrames', 1)) > 1:  # an RT dose: offsets along the normal
            normal = np.cross(orientation[:3], orientation[3:])
            offsets = [float(v) for v in ds.GridFrameOffsetVector]
            for frame, offset in enumerate(offsets):
                slices.append((position + (offset - offsets[0]) * normal, orientation, spacing, values[frame]))
        else:
            slices.append((position, orientation, spacing, values))
    orientation, spacing = slices[0][1], slices[0][2]
    normal = np.cross(orientation[:3], orientation[3:])
    slices.sort(key=lambda s: float(np.dot(s[0], normal)))
    volume = np.stack([s[3] for s in slices]).astype(np.float32)
    volume.tofile(out)
    first, last = slices[0][0], slices[-1][0]
    depth = next((float(v) for v in (getattr(ds, n, None) for n in ('SpacingBetweenSlices', 'SliceThickness'))
                  if v not in (None, '')), 1.0)
    step = (last - first) / (len(slices) - 1) if len(slices) > 1 else normal * depth
    m = np.zeros((3, 4))
    m[:, 0] = LPS @ orientation[:3] * spacing[1]
    m[:, 1] = LPS @ orientation[3:] * spacing[0]
    m[:, 2] = LPS @ step
    m[:, 3] = LPS @ first
    print(' '.join(f'{v:.9g}' for v in m.reshape(-1)), volume.shape[2], volume.shape[1], volume.shape[0])


if __name__ == '__main__':
    main()
