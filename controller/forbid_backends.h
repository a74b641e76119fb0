// Force-included into every rad::controller source: the controller is pure logic and must not
// see MuJoCo, OSMesa or libfranka. Including any of their headers here fails to compile, because
// the names they declare are poisoned. tests/controller checks that this stays true.
#pragma once
#pragma GCC poison mjModel mjData mj_step mj_forward OSMesaContext OSMesaCreateContextExt franka
