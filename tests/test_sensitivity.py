"""The sensitivity analysis recovers an update planted in a synthetic checkpoint pair."""

import json

import numpy as np
import pytest
import torch

from matgns.models.gns import GNS, GNSConfig
from matgns.workflows.sensitivity import analyse, component_of, concentration, write_report

META = {"dim": 2, "bounds": [[0.0, 1.0], [0.0, 1.0]], "vel_mean": [0.0, 0.0], "vel_std": [1e-3, 1e-3],
        "acc_mean": [0.0, 0.0], "acc_std": [1e-4, 1e-4]}  # fmt: skip


def pair():
    torch.manual_seed(0)
    model = GNS(GNSConfig(latent_dim=16, hidden_dim=16, num_message_passing=4), META)
    pre = {f"gns.{k}": v.clone() for k, v in model.state_dict().items()}
    tuned = {k: v.clone() for k, v in pre.items()}
    # Plant: block 0's edge MLP moves by 1.0 in every weight of its second layer, everything else by 1e-4.
    for k in tuned:
        if torch.is_floating_point(tuned[k]) and "acc_" not in k and "vel_" not in k and "bounds" not in k:
            tuned[k] += 1e-4
    tuned["gns.processor.0.edge_mlp.linears.1.weight"] += 1.0
    return pre, tuned


def test_planted_update_is_found_in_its_block():
    pre, tuned = pair()
    result = analyse(pre, tuned, share=0.85)
    comps = result["components"]
    planted = comps["block0.edge"]
    assert planted["update_share"] > 0.9
    assert max(comps, key=lambda c: comps[c]["update_share"]) == "block0.edge"
    # The 256 planted weights (1.0001 each) carry 99.5 % of the update, so 85 % of it takes
    # 0.85 x total / 1.0001 of them: ~219 of all the parameters.
    n = result["parameters"]
    total = 256 * 1.0001 + 1e-4 * (n - 256)
    assert result["total_update"] == pytest.approx(total, rel=1e-6)
    assert result["fraction_for_share"] == pytest.approx(np.ceil(0.85 * total / 1.0001) / n, abs=1.5 / n)
    assert sum(c["update_share"] for c in comps.values()) == pytest.approx(1.0)


def test_concentration_and_component_names():
    assert concentration(np.array([10.0, 0.0, 0.0, 0.0])) == 0.25
    assert concentration(np.ones(100)) == pytest.approx(0.85)
    assert component_of("gns.processor.3.node_mlp.linears.1.weight") == "block3.node"
    assert component_of("gns.edge_encoder.norm.bias") == "encoder.edge"
    assert component_of("decoder.linears.2.bias") == "decoder"


def test_report_files(tmp_path):
    pre, tuned = pair()
    paths = write_report(analyse(pre, tuned), tmp_path)
    data = json.loads(paths["json"].read_text())
    assert "components" in data and "_deltas" not in data
    assert paths["csv"].read_text().startswith("component,parameters,update_share")
    assert paths["png"].stat().st_size > 0
