"""The published dam-break tables, shared by the verification driver and the stability benchmark."""

# Martin, J. C. and Moyce, W. J. (1952), Phil. Trans. R. Soc. A 244, 312-324, column of
# width a = 2.25 in, n^2 = 2 (as transcribed in the project's validation.md, section 4).
FRONT_TABLE = [  # (T, Z)
    (0.41, 1.11), (0.84, 1.22), (1.19, 1.44), (1.43, 1.67), (1.63, 1.89), (1.83, 2.11),
    (1.98, 2.33), (2.20, 2.56), (2.32, 2.78), (2.51, 3.00), (2.65, 3.22), (2.83, 3.44),
    (2.98, 3.67), (3.11, 3.89), (3.33, 4.11)]
HEIGHT_TABLE = [  # (tau, H)
    (0.56, 0.94), (0.77, 0.89), (0.93, 0.83), (1.08, 0.78), (1.28, 0.72), (1.46, 0.67),
    (1.66, 0.61), (1.84, 0.56), (2.00, 0.50), (2.21, 0.44), (2.45, 0.39), (2.70, 0.33),
    (3.06, 0.28), (3.44, 0.22), (4.20, 0.17), (5.25, 0.11), (7.40, 0.06)]
