#ifndef fracas_interfaces_registry_h
#define fracas_interfaces_registry_h

#include <fracas/base/plugin_registry.h>
#include <fracas/interfaces/interface_law.h>

namespace fracas::interfaces
{
  using Registry = PluginRegistry<InterfaceLaw>;
} // namespace fracas::interfaces

#define FRACAS_REGISTER_INTERFACE_LAW(Class, name, description) \
  FRACAS_REGISTER_PLUGIN(::fracas::interfaces::InterfaceLaw,    \
                         Class,                                 \
                         name,                                  \
                         description)

#endif
