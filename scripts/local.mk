# scripts: the analyses, installed under $(pkgdatadir) as the tree holds them
# (paper.dps, tour.dps, paper/, beyond/, lab/), where dps finds them by name from
# any directory (src/lang/scriptpath.h).  A new script, or a new folder with
# its own dir variable, is listed here: tests/install/listed.sh fails on a
# .dps file of the tree that is not installed.
dist_pkgdata_DATA = scripts/paper.dps scripts/tour.dps
paperdir = $(pkgdatadir)/paper
dist_paper_DATA = \
	scripts/paper/anim01-02-explore.dps \
	scripts/paper/eq17-20-linear.dps \
	scripts/paper/fig02-energy.dps \
	scripts/paper/fig03-poincare.dps \
	scripts/paper/fig04-fscan.dps \
	scripts/paper/fig05-06-nnm-branches.dps \
	scripts/paper/fig07-mode-shapes.dps \
	scripts/paper/fig08-09-lp.dps \
	scripts/paper/fig10-12-hb.dps
beyonddir = $(pkgdatadir)/beyond
dist_beyond_DATA = \
	scripts/beyond/atlas-map.dps \
	scripts/beyond/atlas-small.dps \
	scripts/beyond/bif-paper.dps \
	scripts/beyond/fep-branches-paper.dps \
	scripts/beyond/fep-beyond-paper.dps \
	scripts/beyond/fep-paper.dps \
	scripts/beyond/floquet-paper.dps \
	scripts/beyond/folds-mu3-lambda05.dps \
	scripts/beyond/lyapunov-paper.dps \
	scripts/beyond/nnmcont-paper.dps \
	scripts/beyond/resonance-mu1-lambda05.dps
labdir = $(pkgdatadir)/lab
dist_lab_DATA = \
	scripts/lab/normal-modes.dps
DPS_SCRIPTS_INSTALLED = $(dist_pkgdata_DATA) $(dist_paper_DATA) $(dist_beyond_DATA) $(dist_lab_DATA)
# the Slurm batch script for atlases on a cluster (MPI): in the source only
EXTRA_DIST += scripts/cluster/atlas.sbatch
