build-nonc/obj/ws_sim.o: src/ws_sim.c src/ws_sim.h src/ws_internal.h \
 include/windshear.h
src/ws_sim.h:
src/ws_internal.h:
include/windshear.h:
