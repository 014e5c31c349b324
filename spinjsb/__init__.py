"""spinjsb: dynamic analysis of aircraft spins on the JSBSim flight dynamics library.

The bundled airplane is the NASA low-wing general-aviation research airplane (tail
configuration four).  Its aerodynamic data base is ESTIMATED FROM GEOMETRY by strip theory,
not the wind-tunnel rotary-balance data of the reference study; a user's measured data in
the same format replaces it (``--aero-data PATH``).
"""

__version__ = "0.1.0"
