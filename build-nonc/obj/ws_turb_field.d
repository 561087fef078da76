build-nonc/obj/ws_turb_field.o: src/ws_turb_field.c src/ws_internal.h \
 include/windshear.h
src/ws_internal.h:
include/windshear.h:
