// #error stops nothing but reports its message.
#error this configuration is not supported
