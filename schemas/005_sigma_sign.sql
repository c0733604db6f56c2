-- granular-networks results database, schema version 5: the force moment tensor is stored
-- compression positive. Applied by gn::store on top of version 4 inside one transaction (4 -> 5).
-- Versions 2 to 4 stored network_metrics.sigma_* as Sigma_ab = sum over grains g, over the
-- contacts c of g, of r_a F_b (r from the centre of g to the contact point, F the force on g),
-- which is negative under compression. From this version on netan stores Sigma_ab = -sum r_a F_b,
-- positive under compression (Tr Sigma > 0 for a loaded bed), the sign of compress's stress
-- (snapshots.pressure > 0 for a jammed packing); docs/network.md states the convention. The rows
-- already stored are negated here, so that one database holds one convention whichever netan
-- wrote them.
UPDATE network_metrics
   SET sigma_xx = -sigma_xx, sigma_xy = -sigma_xy, sigma_yx = -sigma_yx, sigma_yy = -sigma_yy,
       sigma_trace = -sigma_trace;
