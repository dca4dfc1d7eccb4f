#!/usr/bin/python3
# mricron-data's ch2 MRI template (181x217x181 uint8) resampled (nearest) to 512x512x400 int16,
# v * 8 - 1000 (CT-like), 0.45 x 0.45 x 0.5 mm, written as one NIfTI-1 file: the large scan the
# import and bricks comparisons share. Usage: bench/resampled-mri.py OUT.nii
import gzip, struct, sys
import numpy as np
raw = gzip.open('/usr/share/mricron/templates/ch2.nii.gz').read()
d = np.frombuffer(raw, np.uint8, count=181 * 217 * 181, offset=352).reshape(181, 217, 181)
z, y, x = (np.arange(400) * 181 // 400), (np.arange(512) * 217 // 512), (np.arange(512) * 181 // 512)
v = (d[z][:, y][:, :, x].astype(np.int16) * 8 - 1000).astype(np.int16)
h = bytearray(352)
struct.pack_into('<i', h, 0, 348)
struct.pack_into('<8h', h, 40, 3, 512, 512, 400, 1, 1, 1, 1)
struct.pack_into('<hh', h, 70, 4, 16)
struct.pack_into('<8f', h, 76, 1, 0.45, 0.45, 0.5, 0, 0, 0, 0)
struct.pack_into('<f', h, 108, 352.0)
struct.pack_into('<2f', h, 112, 1.0, 0.0)
struct.pack_into('<h', h, 254, 1)
struct.pack_into('<12f', h, 280, 0.45, 0, 0, -115, 0, 0.45, 0, -115, 0, 0, 0.5, -100)
h[344:348] = b'n+1\0'
open(sys.argv[1], 'wb').write(bytes(h) + v.tobytes())
