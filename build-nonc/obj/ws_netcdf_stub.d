build-nonc/obj/ws_netcdf_stub.o: src/ws_netcdf_stub.c src/ws_internal.h \
 include/windshear.h
src/ws_internal.h:
include/windshear.h:
