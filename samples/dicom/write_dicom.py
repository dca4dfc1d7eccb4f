#!/usr/bin/python3
"""Writes a NIfTI-1 scan as DICOM with pydicom, as a scanner would export it: one file a slice
(or one enhanced multi-frame file), each slice placed by ImagePositionPatient and
ImageOrientationPatient in DICOM's LPS+ frame, for the importer's tests and samples to compare
against the NIfTI import of the same scan.

  write_dicom.py IN.nii[.gz] OUT_DIR [--shuffle] [--rescale | --varying-rescale] [--rle] [--enhanced] [--reverse]
                 [--oblique DEG] [--drop K] [--series N] [--nifti OUT.nii] [--every N]

--shuffle    file names and InstanceNumbers in a random order (neither gives the slices' order)
--rescale    stored as uint16 (2 v + 5) with RescaleSlope 0.5 and RescaleIntercept -2.5
--varying-rescale  each slice its own rescale (as PET's): slope 0.5 or 0.25, intercept 0 to -2
--rle        RLE Lossless transfer syntax
--enhanced   one Enhanced MR file, its frames placed by per-frame functional groups
--reverse    slices (or frames) written from the last to the first
--oblique    the scan turned DEG degrees about an oblique axis (both outputs)
--drop K     slice K left out (a series with a gap)
--series N   the SeriesNumber (a new SeriesInstanceUID each run)
--nifti      also writes the scan, with the same (turned) sform, as an uncompressed NIfTI-1
--every N    only every N-th slice along z (a smaller scan)
"""
import argparse
import gzip
import math
import os
import random
import struct

import numpy as np
import pydicom
from pydicom.dataset import FileDataset, FileMetaDataset, Dataset
from pydicom.sequence import Sequence
from pydicom.uid import ExplicitVRLittleEndian, RLELossless, generate_uid

NIFTI_TYPES = {2: np.uint8, 4: np.int16, 16: np.float32, 512: np.uint16}
LPS = np.diag([-1.0, -1.0, 1.0])  # RAS+ to LPS+ (its own inverse)


def read_nifti(path):
    raw = (gzip.open if path.endswith('.gz') else open)(path, 'rb').read()
    if struct.unpack('<i', raw[:4])[0] != 348:
        raise SystemExit(path + ': not a little-endian NIfTI-1 file')
    dim = struct.unpack('<8h', raw[40:56])
    dtype = NIFTI_TYPES[struct.unpack('<h', raw[70:72])[0]]
    offset = int(struct.unpack('<f', raw[108:112])[0])
    if struct.unpack('<h', raw[254:256])[0] <= 0:
        raise SystemExit(path + ': the writer needs an sform')
    srow = np.array(struct.unpack('<12f', raw[280:328]), dtype=np.float64).reshape(3, 4)
    nx, ny, nz = dim[1:4]
    data = np.frombuffer(raw, dtype, count=nx * ny * nz, offset=offset).reshape(nz, ny, nx)
    return data, srow


def write_nifti(path, data, srow):
    nz, ny, nx = data.shape
    code = {np.dtype(t): c for c, t in NIFTI_TYPES.items()}[data.dtype]
    h = bytearray(352)
    struct.pack_into('<i', h, 0, 348)
    struct.pack_into('<8h', h, 40, 3, nx, ny, nz, 1, 1, 1, 1)
    struct.pack_into('<hh', h, 70, code, data.dtype.itemsize * 8)
    struct.pack_into('<8f', h, 76, 1.0, *[float(np.linalg.norm(srow[:, a])) for a in range(3)], 0, 0, 0, 0)
    struct.pack_into('<f', h, 108, 352.0)
    struct.pack_into('<2f', h, 112, 1.0, 0.0)
    struct.pack_into('<h', h, 254, 4)
    struct.pack_into('<12f', h, 280, *srow.reshape(-1))
    h[344:348] = b'n+1\0'
    with open(path, 'wb') as f:
        f.write(bytes(h) + np.ascontiguousarray(data).tobytes())


def turned(srow, degrees):
    """The sform turned about the axis (1, 2, 3) through the scan's corner."""
    a = np.array([1.0, 2.0, 3.0]) / math.sqrt(14.0)
    t = math.radians(degrees)
    k = np.array([[0, -a[2], a[1]], [a[2], 0, -a[0]], [-a[1], a[0], 0]])
    rot = np.eye(3) + math.sin(t) * k + (1 - math.cos(t)) * k @ k
    out = srow.copy()
    out[:, :3] = rot @ srow[:, :3]
    return out


def base(meta_sop, args, study, series, frame_of_reference):
    meta = FileMetaDataset()
    meta.MediaStorageSOPClassUID = meta_sop
    meta.MediaStorageSOPInstanceUID = generate_uid()
    meta.TransferSyntaxUID = ExplicitVRLittleEndian
    ds = FileDataset(None, {}, file_meta=meta, preamble=b'\0' * 128)
    ds.SOPClassUID = meta_sop
    ds.SOPInstanceUID = meta.MediaStorageSOPInstanceUID
    ds.Modality = 'MR'
    ds.PatientName = 'Volt^Test'
    ds.PatientID = 'volt'
    ds.StudyInstanceUID = study
    ds.SeriesInstanceUID = series
    ds.FrameOfReferenceUID = frame_of_reference
    ds.SeriesNumber = args.series
    ds.SeriesDescription = 'written by write_dicom.py'
    ds.SamplesPerPixel = 1
    ds.PhotometricInterpretation = 'MONOCHROME2'
    return ds


def pixels_of(ds, slices, args, k=0):
    """Sets the pixel module for an array of (frames, rows, columns); k: the slice's number."""
    if args.varying_rescale:
        slope, intercept = (0.5, 0.25)[k % 2], -float(k % 3)
        stored = np.rint((slices.astype(np.float64) - intercept) / slope).astype(np.uint16)
        ds.RescaleSlope, ds.RescaleIntercept = f'{slope:g}', f'{intercept:g}'
    elif args.rescale:
        stored = (slices.astype(np.uint16) * 2 + 5).astype(np.uint16)
        ds.RescaleSlope, ds.RescaleIntercept = '0.5', '-2.5'
    else:
        stored = slices.astype(np.int16)
    ds.Rows, ds.Columns = stored.shape[1], stored.shape[2]
    ds.BitsAllocated = ds.BitsStored = 16
    ds.HighBit = 15
    ds.PixelRepresentation = 0 if args.rescale or args.varying_rescale else 1
    ds.PixelData = np.ascontiguousarray(stored if stored.shape[0] > 1 else stored[0]).tobytes()
    if args.rle:
        ds.compress(RLELossless)


def main():
    p = argparse.ArgumentParser()
    p.add_argument('nifti_in')
    p.add_argument('out')
    for flag in ('--shuffle', '--rescale', '--varying-rescale', '--rle', '--enhanced', '--reverse'):
        p.add_argument(flag, action='store_true')
    p.add_argument('--oblique', type=float, default=0.0)
    p.add_argument('--drop', type=int, default=-1)
    p.add_argument('--series', type=int, default=1)
    p.add_argument('--nifti')
    p.add_argument('--every', type=int, default=1)
    args = p.parse_args()

    data, srow = read_nifti(args.nifti_in)
    if args.every > 1:
        data = data[::args.every]
        srow[:, 2] *= args.every
    if args.oblique:
        srow = turned(srow, args.oblique)
    os.makedirs(args.out, exist_ok=True)
    if args.nifti:
        write_nifti(args.nifti, data, srow)

    col, row, normal = srow[:, 0], srow[:, 1], srow[:, 2]
    orientation = list(LPS @ col / np.linalg.norm(col)) + list(LPS @ row / np.linalg.norm(row))
    spacing = [float(np.linalg.norm(row)), float(np.linalg.norm(col))]
    position = lambda k: [float(x) for x in LPS @ (srow @ np.array([0.0, 0.0, k, 1.0]))]
    ks = [k for k in range(data.shape[0]) if k != args.drop]
    if args.reverse:
        ks.reverse()
    study, series, frame_of_reference = generate_uid(), generate_uid(), generate_uid()
    rng = random.Random(7)

    if args.enhanced:
        ds = base('1.2.840.10008.5.1.4.1.1.4.1', args, study, series, frame_of_reference)
        ds.NumberOfFrames = len(ks)
        shared = Dataset()
        measures = Dataset()
        measures.PixelSpacing = [f'{s:.10g}' for s in spacing]
        measures.SliceThickness = f'{float(np.linalg.norm(normal)):.10g}'
        plane = Dataset()
        plane.ImageOrientationPatient = [f'{v:.10g}' for v in orientation]
        shared.PixelMeasuresSequence = Sequence([measures])
        shared.PlaneOrientationSequence = Sequence([plane])
        ds.SharedFunctionalGroupsSequence = Sequence([shared])
        frames = []
        for k in ks:
            place = Dataset()
            place.ImagePositionPatient = [f'{v:.10g}' for v in position(k)]
            group = Dataset()
            group.PlanePositionSequence = Sequence([place])
            frames.append(group)
        ds.PerFrameFunctionalGroupsSequence = Sequence(frames)
        pixels_of(ds, data[ks], args)
        ds.save_as(os.path.join(args.out, 'enhanced.dcm'), write_like_original=False)
        return

    names = list(range(len(ks)))
    if args.shuffle:
        rng.shuffle(names)
    for n, k in zip(names, ks):
        ds = base('1.2.840.10008.5.1.4.1.1.4', args, study, series, frame_of_reference)
        ds.InstanceNumber = n + 1
        ds.ImagePositionPatient = [f'{v:.10g}' for v in position(k)]
        ds.ImageOrientationPatient = [f'{v:.10g}' for v in orientation]
        ds.PixelSpacing = [f'{s:.10g}' for s in spacing]
        ds.SliceThickness = f'{float(np.linalg.norm(normal)):.10g}'
        pixels_of(ds, data[k:k + 1], args, k)
        ds.save_as(os.path.join(args.out, f'IM{n:05d}'), write_like_original=False)


if __name__ == '__main__':
    main()
