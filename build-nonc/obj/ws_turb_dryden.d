build-nonc/obj/ws_turb_dryden.o: src/ws_turb_dryden.c src/ws_internal.h \
 include/windshear.h
src/ws_internal.h:
include/windshear.h:
