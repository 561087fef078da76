build-nonc/obj/ws_eom.o: src/ws_eom.c src/ws_sim.h src/ws_internal.h \
 include/windshear.h
src/ws_sim.h:
src/ws_internal.h:
include/windshear.h:
