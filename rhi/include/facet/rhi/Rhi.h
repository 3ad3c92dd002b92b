#pragma once
// Everything an application of the RHI needs, in one include.
#include "facet/rhi/BlockLayout.h"
#include "facet/rhi/CommandEncoder.h"
#include "facet/rhi/Device.h"
#include "facet/rhi/ParameterBlock.h"
#include "facet/rhi/Program.h"
#include "facet/rhi/Resources.h"
#include "facet/rhi/Types.h"
