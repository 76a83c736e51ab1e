"""``model=gns``: a plain GNS pretrained from scratch on one material."""

from matgns.lit.module import GNSModule


class PretrainModule(GNSModule):
    method = "pretrain"
    order = 0
