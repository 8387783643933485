# The couplings of the analyses along the lifetime's decay (issue #23 item 4): survival until re-entry, the cut
# hazard and the large-object flux of the compliance draws. A layer above the analysis modules, below the CLI.
dtes_add_module(coupling
  src/reentry_exposure.cpp)
target_link_libraries(dtes_coupling PUBLIC dtes::debris dtes::survivability dtes::lifetime)
