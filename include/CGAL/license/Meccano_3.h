// Copyright (c) 2026 The Meccano_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The license notice of CGAL's packages, for Meccano_3: every header of the package that holds an
// algorithm includes it first. Meccano_3 has no commercial license: it is always used under the
// terms of the GPLv3+, which a caller who defines CGAL_LICENSE_WARNING or CGAL_LICENSE_ERROR is told.

#ifndef CGAL_LICENSE_MECCANO_3_H
#define CGAL_LICENSE_MECCANO_3_H

#include <CGAL/config.h>
#include <CGAL/license.h>

#if defined(CGAL_LICENSE_WARNING)
CGAL_pragma_warning("You use the CGAL Meccano_3 package under the terms of the GPLv3+.")
#endif

#ifdef CGAL_LICENSE_ERROR
#error "You use the CGAL Meccano_3 package under the terms of the GPLv3+. \
You get this error, as you defined CGAL_LICENSE_ERROR."
#endif

#endif // CGAL_LICENSE_MECCANO_3_H
