// Explicit instantiations of the runtime templates for the type Scalar, each guarded by
// its header's include guard so that only what the including file pulled in is used.
// Included by the generated standalone_header.cpp files (see CMakeLists.txt).
#ifdef ROTORFORGE_RUNTIME_TYPES_HPP
template struct rotorforge::Reference<Scalar>;
template struct rotorforge::Command<Scalar>;
#endif
#ifdef ROTORFORGE_RUNTIME_VEHICLE_HPP
template struct rotorforge::VehicleParams<Scalar>;
template struct rotorforge::ModelCoefficients<Scalar>;
template rotorforge::VehicleParams<Scalar> rotorforge::paper_vehicle<Scalar>() noexcept;
#endif
#ifdef ROTORFORGE_RUNTIME_MIXER_HPP
template class rotorforge::Mixer<Scalar>;
#endif
#ifdef ROTORFORGE_RUNTIME_SWITCHING_HPP
template Scalar rotorforge::switching_function<Scalar>(rotorforge::Switching, Scalar,
                                                       Scalar) noexcept;
#endif
#ifdef ROTORFORGE_RUNTIME_COMMAND_FILTER_HPP
template struct rotorforge::FilteredCommand<Scalar>;
template class rotorforge::CommandFilter<Scalar>;
#endif
#ifdef ROTORFORGE_RUNTIME_CONTROL_FILTER_HPP
template class rotorforge::ControlFilter<Scalar, 3>;
#endif
#ifdef ROTORFORGE_RUNTIME_DESIRED_ATTITUDE_HPP
template struct rotorforge::DesiredAttitude<Scalar>;
template struct rotorforge::Heading<Scalar>;
template struct rotorforge::HeadingMemo<Scalar>;
template void rotorforge::virtual_controls<Scalar>(Scalar, Scalar, Scalar, Scalar,
                                                   Scalar (&)[3]) noexcept;
template rotorforge::DesiredAttitude<Scalar> rotorforge::desired_attitude<Scalar>(
    Scalar, Scalar, Scalar, Scalar, Scalar, Scalar) noexcept;
template rotorforge::DesiredAttitude<Scalar> rotorforge::printed_eq42<Scalar>(
    Scalar, Scalar, Scalar, Scalar) noexcept;
#endif
#ifdef ROTORFORGE_RUNTIME_ATTITUDE_SMC_HPP
template struct rotorforge::AttitudeTarget<Scalar>;
template struct rotorforge::AttitudeErrors<Scalar>;
template void rotorforge::attitude_drift<Scalar>(const rotorforge::ModelCoefficients<Scalar>&,
                                                 const Scalar (&)[12], Scalar,
                                                 Scalar (&)[3]) noexcept;
template rotorforge::AttitudeErrors<Scalar> rotorforge::attitude_errors<Scalar>(
    const Scalar (&)[12], const rotorforge::AttitudeTarget<Scalar>&, const Scalar (&)[3]) noexcept;
template rotorforge::AttitudeErrors<Scalar> rotorforge::equivalent_control<Scalar>(
    const rotorforge::ModelCoefficients<Scalar>&, const Scalar (&)[12], Scalar,
    const rotorforge::AttitudeTarget<Scalar>&, const Scalar (&)[3], Scalar (&)[3]) noexcept;
template class rotorforge::AttitudeSmc<Scalar>;
#endif
#ifdef ROTORFORGE_RUNTIME_ATTITUDE_BACKSTEPPING_HPP
template class rotorforge::AttitudeBackstepping<Scalar>;
#endif
#ifdef ROTORFORGE_RUNTIME_POSITION_BACKSTEPPING_HPP
template struct rotorforge::PositionLoop<Scalar>;
template class rotorforge::PositionBackstepping<Scalar>;
#endif
#ifdef ROTORFORGE_RUNTIME_GAINS_HPP
template struct rotorforge::ControllerGains<Scalar>;
template rotorforge::ControllerGains<Scalar> rotorforge::default_gains<Scalar>() noexcept;
#endif
#ifdef ROTORFORGE_RUNTIME_CONTROLLER_HPP
template struct rotorforge::ControllerConfig<Scalar>;
template struct rotorforge::ControllerDiagnostics<Scalar>;
template class rotorforge::Controller<Scalar>;
#endif
#ifdef ROTORFORGE_RUNTIME_ROTOR_FAULT_ESTIMATOR_HPP
template class rotorforge::RotorFaultEstimator<Scalar>;
#endif
