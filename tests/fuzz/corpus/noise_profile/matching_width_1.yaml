model: kinect-fast
matching_width: 1
shadow: {enabled: true}
quantization: {enabled: true, steps_per_px: 8, depth_unit: 0.001}
distortion: {enabled: true, amplitude_px: 0.1, scale_px: 128}
dropout: {enabled: true, range: true, grazing_deg: 80, grazing_ramp_deg: 5, window_px: 9, min_consistent: 0.83333333333333337, jump_px: 0.5}
lateral: {enabled: true, sigma_px: 0.3, method: resample}
axial: {enabled: true, base: 0.0008, quadratic: 0.0026, z_offset: 0.4, angular: 0.0001, correlation_px: 13}
