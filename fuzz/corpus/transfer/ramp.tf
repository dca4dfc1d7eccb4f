# value r g b alpha
0 0 0 0 0
0.5 1 0.5 0 0.25 # mid
1 1 1 1 1
