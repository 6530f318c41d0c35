"""Pure numpy rotor aeromechanics engine: SI units and radians inside, no I/O, no global state.

One module per physical topic of P. P. Friedmann's AE 545 notes, *Aeromechanics of Rotary Wing
Vehicles* (see ``docs/physics/axial-flight.md``): :mod:`atmosphere`, :mod:`momentum`,
:mod:`blade_element`, and the shared blocks :mod:`rotor`, :mod:`airfoil`, :mod:`errors`.
"""
