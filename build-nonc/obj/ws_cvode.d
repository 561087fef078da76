build-nonc/obj/ws_cvode.o: src/ws_cvode.c src/ws_sim.h src/ws_internal.h \
 include/windshear.h
src/ws_sim.h:
src/ws_internal.h:
include/windshear.h:
