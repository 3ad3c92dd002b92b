// unorm / snorm modify the float (or float vector) element of a texture or typed buffer only.
RWTexture2D<unorm uint> counts;
