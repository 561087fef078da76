build-nonc/obj/ws_aircraft.o: src/ws_aircraft.c src/ws_internal.h \
 include/windshear.h
src/ws_internal.h:
include/windshear.h:
